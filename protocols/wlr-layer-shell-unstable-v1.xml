<?xml version="1.0" encoding="UTF-8"?>
<!-- The layer-shell interface as wlroots 0.15 implements it (version 4). Debian 12 ships
     the library but not this XML; bubbles needs the generated header for the enums that
     wlr_layer_shell_v1.h names. Wire order of requests and events follows the interface. -->
<protocol name="wlr_layer_shell_unstable_v1">
  <interface name="zwlr_layer_shell_v1" version="4">
    <description summary="surfaces that sit in layers of an output">
      Panels, docks, backgrounds and lock screens: surfaces anchored to an output edge in one
      of four layers, which bubbles draws without warping.
    </description>
    <request name="get_layer_surface">
      <description summary="give a surface the layer role"/>
      <arg name="id" type="new_id" interface="zwlr_layer_surface_v1"/>
      <arg name="surface" type="object" interface="wl_surface"/>
      <arg name="output" type="object" interface="wl_output" allow-null="true"/>
      <arg name="layer" type="uint" enum="layer"/>
      <arg name="namespace" type="string"/>
    </request>
    <enum name="error">
      <entry name="role" value="0"/>
      <entry name="invalid_layer" value="1"/>
      <entry name="already_constructed" value="2"/>
    </enum>
    <enum name="layer">
      <entry name="background" value="0"/>
      <entry name="bottom" value="1"/>
      <entry name="top" value="2"/>
      <entry name="overlay" value="3"/>
    </enum>
    <request name="destroy" type="destructor" since="3">
      <description summary="destroy the layer shell object"/>
    </request>
  </interface>

  <interface name="zwlr_layer_surface_v1" version="4">
    <description summary="a surface in a layer">
      Placed by its anchor edges, size, margins and exclusive zone.
    </description>
    <request name="set_size">
      <arg name="width" type="uint"/>
      <arg name="height" type="uint"/>
    </request>
    <request name="set_anchor">
      <arg name="anchor" type="uint" enum="anchor"/>
    </request>
    <request name="set_exclusive_zone">
      <arg name="zone" type="int"/>
    </request>
    <request name="set_margin">
      <arg name="top" type="int"/>
      <arg name="right" type="int"/>
      <arg name="bottom" type="int"/>
      <arg name="left" type="int"/>
    </request>
    <enum name="keyboard_interactivity">
      <entry name="none" value="0"/>
      <entry name="exclusive" value="1"/>
      <entry name="on_demand" value="2" since="4"/>
    </enum>
    <request name="set_keyboard_interactivity">
      <arg name="keyboard_interactivity" type="uint" enum="keyboard_interactivity"/>
    </request>
    <request name="get_popup">
      <arg name="popup" type="object" interface="xdg_popup"/>
    </request>
    <request name="ack_configure">
      <arg name="serial" type="uint"/>
    </request>
    <request name="destroy" type="destructor"/>
    <event name="configure">
      <arg name="serial" type="uint"/>
      <arg name="width" type="uint"/>
      <arg name="height" type="uint"/>
    </event>
    <event name="closed"/>
    <enum name="error">
      <entry name="invalid_surface_state" value="0"/>
      <entry name="invalid_size" value="1"/>
      <entry name="invalid_anchor" value="2"/>
      <entry name="invalid_keyboard_interactivity" value="3"/>
    </enum>
    <enum name="anchor" bitfield="true">
      <entry name="top" value="1"/>
      <entry name="bottom" value="2"/>
      <entry name="left" value="4"/>
      <entry name="right" value="8"/>
    </enum>
    <request name="set_layer" since="2">
      <arg name="layer" type="uint" enum="zwlr_layer_shell_v1.layer"/>
    </request>
  </interface>
</protocol>
