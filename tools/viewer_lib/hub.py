# SPDX-License-Identifier: MIT
"""Fan-out to the browsers: each open page has a sender of its own, so a slow or stalled browser
loses frames and never delays the world link or the other pages.

A frame goes into each page's one-frame slot (a newer frame replaces one not yet sent); other
messages (the lab, errors, answers) queue, at most MAX_QUEUED per page, the oldest dropped and
counted beyond that."""
import asyncio
import collections

MAX_QUEUED = 256


class Page:
    def __init__(self, ws, peer):
        self.ws = ws
        self.peer = peer
        self.frame = None
        self.queue = collections.deque()
        self.wake = asyncio.Event()
        self.sent_frames = 0
        self.dropped_frames = 0
        self.dropped_messages = 0
        self.task = None

    def put_frame(self, text):
        if self.frame is not None:
            self.dropped_frames += 1
        self.frame = text
        self.wake.set()

    def put(self, text):
        if len(self.queue) >= MAX_QUEUED:
            self.queue.popleft()
            self.dropped_messages += 1
        self.queue.append(text)
        self.wake.set()

    async def run(self):
        try:
            while not self.ws.closed:
                await self.wake.wait()
                self.wake.clear()
                while self.queue:
                    await self.ws.send_str(self.queue.popleft())
                if self.frame is not None:
                    text, self.frame = self.frame, None
                    await self.ws.send_str(text)
                    self.sent_frames += 1
        except (ConnectionError, RuntimeError, asyncio.CancelledError):
            pass


class Hub:
    def __init__(self):
        self.pages = set()
        self.frames_made = 0

    def add(self, ws, peer):
        p = Page(ws, peer)
        p.task = asyncio.ensure_future(p.run())
        self.pages.add(p)
        return p

    def remove(self, page):
        self.pages.discard(page)
        if page.task:
            page.task.cancel()

    def frame(self, text):
        self.frames_made += 1
        for p in self.pages:
            p.put_frame(text)

    def broadcast(self, text):
        for p in self.pages:
            p.put(text)

    def counters(self):
        return {"pages": len(self.pages), "frames_made": self.frames_made,
                "frames_dropped": sum(p.dropped_frames for p in self.pages),
                "messages_dropped": sum(p.dropped_messages for p in self.pages)}
