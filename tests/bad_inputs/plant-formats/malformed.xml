<?xml version="1.0"?>
<model><point name="A"
