<?xml version="1.0" encoding="UTF-8"?>
<protocol name="bubbles_control_unstable_v1">
  <copyright>
    Copyright the bubbles authors. MIT licence.
  </copyright>
  <interface name="zbubbles_control_v1" version="1">
    <description summary="drive and inspect a bubbles compositor">
      The compositor's programming interface: bubblectl, tests and scripts use it. Every
      request answers through a result object of its own, so a request that fails (an
      unknown bubble, a bad argument) reports an error there and the client stays connected.
      Answers are JSON documents; they may be longer than one Wayland message and arrive in
      chunks.
    </description>
    <request name="destroy" type="destructor">
      <description summary="release the control object"/>
    </request>
    <request name="list">
      <description summary="every bubble, back to front">
        The answer is a JSON array with one object per bubble: id, app_id, title, pose,
        rect, shape, vdelta, mode and outline (in table coordinates).
      </description>
      <arg name="result" type="new_id" interface="zbubbles_control_result_v1"/>
    </request>
    <request name="map_point">
      <description summary="a table point to the content under it">
        The answer is a JSON object with the bubble id, the region (S, C or none), and the
        surface-local point of the client, or null where the point is off the bubble.
      </description>
      <arg name="result" type="new_id" interface="zbubbles_control_result_v1"/>
      <arg name="bubble" type="uint"/>
      <arg name="x" type="fixed"/>
      <arg name="y" type="fixed"/>
    </request>
    <request name="stats">
      <description summary="frame statistics">
        The answer is a JSON object with, per output, the frames drawn and the wall and CPU
        milliseconds a frame took (last and mean).
      </description>
      <arg name="result" type="new_id" interface="zbubbles_control_result_v1"/>
    </request>
    <request name="repaint">
      <description summary="repaint every output in full">
        The next frames of every output (count of them) repaint everything, as if all were
        damaged, and the statistics start again: for measuring the painter.
      </description>
      <arg name="result" type="new_id" interface="zbubbles_control_result_v1"/>
      <arg name="frames" type="uint"/>
    </request>
    <request name="add_chunk">
      <description summary="append to the pending operation">
        Operations are JSON documents, which may be longer than one Wayland message: the
        client sends one in chunks, then run.
      </description>
      <arg name="chunk" type="string"/>
    </request>
    <request name="run">
      <description summary="run the pending operation">
        The pending document (made of the chunks sent since the last run) is an object with
        "op" naming the operation and its arguments: edit (id, x0, y0, x1, y1: a freeform drag
        in table coordinates), shape (id, points: content coordinates), align (id, dx, dy,
        zoom, angle in degrees), focus (id, dx, dy), vdelta (id, value), ddelta (id, value),
        mode (id, mode: potential, distance or convex), move (id, x, y), rotate (id,
        degrees), scale (id, factor), raise (id), lower (id), clone (id, optional x, y: the
        answer is the new bubble), delete (ids: an array; the answer lists them), cut (ids), paste (optional x, y: the
        answer lists the new bubbles), instantiate (points: a closed curve
        on the table), cycle (id), swap (ids: two), undo (id), annotate (id,
        points: table coordinates, optional width and colour), clear-annotations (id). The answer
        is the bubble as list describes it; failures (an unknown bubble, a bad argument) are failed events, and the
        bubble is unchanged.
      </description>
      <arg name="result" type="new_id" interface="zbubbles_control_result_v1"/>
    </request>
    <request name="map_surface_point">
      <description summary="a point of the client's main surface to the table">
        The forward mapping: surface-local coordinates through the warp and the pose. The
        answer is a JSON object with the bubble id, the region (S or C) and the table point,
        or null where the point is outside the bubble's content.
      </description>
      <arg name="result" type="new_id" interface="zbubbles_control_result_v1"/>
      <arg name="bubble" type="uint"/>
      <arg name="x" type="fixed"/>
      <arg name="y" type="fixed"/>
    </request>
  </interface>

  <interface name="zbubbles_control_result_v1" version="1">
    <description summary="the answer to one control request">
      Zero or more data events, then exactly one of done or failed; the compositor destroys
      the object after that.
    </description>
    <event name="data">
      <description summary="the next chunk of the JSON answer"/>
      <arg name="chunk" type="string"/>
    </event>
    <event name="done">
      <description summary="the answer is complete"/>
    </event>
    <enum name="error">
      <entry name="unknown_bubble" value="1"/>
      <entry name="invalid_argument" value="2"/>
      <entry name="failed" value="3"/>
    </enum>
    <event name="failed">
      <description summary="the request failed"/>
      <arg name="code" type="uint" enum="error"/>
      <arg name="message" type="string"/>
    </event>
  </interface>
</protocol>
