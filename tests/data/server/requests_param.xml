<!-- Ciber-Rato parameters for the requests and latency test (tests/python/test_iwsimd.py): IR sensors
     and the compass are requestable, at most two requests a cycle, IR readings 3 cycles old,
     compass readings 2 cycles old. -->
<Parameters SimTime="1800" CycleTime="50" NRequestsPerCycle="2" ObstacleRequestable="On"
            CompassRequestable="On" ObstacleLatency="3" CompassLatency="2"/>
