// SPDX-License-Identifier: MIT
// The page's message list: every refusal and error is shown, newest first, and kept (bounded)
// in window.iwsimViewer.messages for tests.
const MAX = 200;
export const messages = [];

export function say(text, error = false) {
  messages.push({ text, error, at: Date.now() });
  if (messages.length > MAX) messages.shift();
  const ol = document.getElementById("messages");
  const li = document.createElement("li");
  li.textContent = text;
  if (error) li.className = "error";
  ol.prepend(li);
  while (ol.children.length > MAX) ol.lastChild.remove();
}
