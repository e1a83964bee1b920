<?xml version="1.0"?>
<model version="7.0.0" name="m">

</model>
