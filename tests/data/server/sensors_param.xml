<!-- Ciber-Rato parameters switching its optional sensors (tests/python/test_iwsimd.py): GPS, the
     beacon sensors and the Score on, the compass off. -->
<Parameters SimTime="1800" CycleTime="50" GPS="On" BeaconSensor="On" CompassSensor="Off" ScoreSensor="On"/>
