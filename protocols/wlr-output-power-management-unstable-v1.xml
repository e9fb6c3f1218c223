<?xml version="1.0" encoding="UTF-8"?>
<!-- The output power interface as wlroots 0.15 implements it (version 1): wlroots' header
     includes its server header, and bubbles' own test client speaks it. Debian 12 does not
     ship this XML. Requests and events are in wire order. -->
<protocol name="wlr_output_power_management_unstable_v1">
  <interface name="zwlr_output_power_manager_v1" version="1">
    <description summary="turns outputs on and off">
      Idle managers use it to blank screens (DPMS) and to light them again.
    </description>
    <request name="get_output_power">
      <arg name="id" type="new_id" interface="zwlr_output_power_v1"/>
      <arg name="output" type="object" interface="wl_output"/>
    </request>
    <request name="destroy" type="destructor"/>
  </interface>

  <interface name="zwlr_output_power_v1" version="1">
    <description summary="the power of one output">
      Tells its mode at once and whenever it changes.
    </description>
    <enum name="mode">
      <entry name="off" value="0"/>
      <entry name="on" value="1"/>
    </enum>
    <enum name="error">
      <entry name="invalid_mode" value="1"/>
    </enum>
    <request name="set_mode">
      <arg name="mode" type="uint" enum="mode"/>
    </request>
    <request name="destroy" type="destructor"/>
    <event name="mode">
      <arg name="mode" type="uint" enum="mode"/>
    </event>
    <event name="failed"/>
  </interface>
</protocol>
