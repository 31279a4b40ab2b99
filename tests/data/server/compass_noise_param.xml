<!-- Ciber-Rato parameters with a compass noise of 5 degrees and no other noise
     (tests/python/test_ciberrato_fidelity.py). -->
<Parameters SimTime="5000" CycleTime="50" CompassNoise="5" BeaconNoise="0" ObstacleNoise="0"
            MotorsNoise="0" GPS="Off" BeaconSensor="On"/>
