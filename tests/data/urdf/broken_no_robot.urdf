<?xml version="1.0"?>
<model name="not_a_robot">
  <link name="base"/>
</model>
