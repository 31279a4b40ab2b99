<!-- Ciber-Rato parameters with every noise figure 0 and the beacon sensor on, for the fidelity
     test (tests/python/test_ciberrato_fidelity.py): readings must then be exactly the real
     server's. -->
<Parameters SimTime="5000" CycleTime="50" CompassNoise="0" BeaconNoise="0" ObstacleNoise="0"
            MotorsNoise="0" GPS="Off" BeaconSensor="On" CompassSensor="On" NRequestsPerCycle="4"/>
