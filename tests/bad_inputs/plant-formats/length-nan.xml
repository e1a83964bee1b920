<?xml version="1.0"?>
<model version="7.0.0" name="m">
<point name="A" positionX="0" positionY="0"/>
<point name="B" positionX="3000" positionY="0"/>
<path name="P" sourcePoint="A" destinationPoint="B" length="nan"/>
<location name="L"><link point="A"/><link point="B"/></location>

</model>
