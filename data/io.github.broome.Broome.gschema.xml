<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!-- Broome's settings: defaults for new bones and clips, playback, onion skin, autosave, the
     window's size, and the last export options (the dialog starts from these). -->
<schemalist gettext-domain="broome">
  <schema id="io.github.broome.Broome" path="/io/github/broome/Broome/">
    <key name="default-euler-order" type="s">
      <choices>
        <choice value="XYZ"/>
        <choice value="XZY"/>
        <choice value="YZX"/>
        <choice value="YXZ"/>
        <choice value="ZXY"/>
        <choice value="ZYX"/>
        <choice value="XYX"/>
        <choice value="XZX"/>
        <choice value="YZY"/>
        <choice value="YXY"/>
        <choice value="ZXZ"/>
        <choice value="ZYZ"/>
        <choice value="rXYZ"/>
        <choice value="rXZY"/>
        <choice value="rYZX"/>
        <choice value="rYXZ"/>
        <choice value="rZXY"/>
        <choice value="rZYX"/>
        <choice value="rXYX"/>
        <choice value="rXZX"/>
        <choice value="rYZY"/>
        <choice value="rYXY"/>
        <choice value="rZXZ"/>
        <choice value="rZYZ"/>
      </choices>
      <default>'XYZ'</default>
      <summary>Euler order of new bones</summary>
      <description>The order, by name as in the keyframe dialog, in which new bones show and take their Euler angles. "XYZ" turns about X first, about the parent's fixed axes; an "r" prefix means each turn is about the axes the previous ones moved.</description>
    </key>
    <key name="playback-rate" type="d">
      <range min="0" max="1000"/>
      <default>30</default>
      <summary>Playback rate</summary>
      <description>Frames per second at which playback samples the clip; 0 samples every frame the display draws.</description>
    </key>
    <key name="key-rate" type="d">
      <range min="0.1" max="1000"/>
      <default>10</default>
      <summary>Key rate of new clips</summary>
      <description>Frames per second of the key grid of new clips; in-betweens fill the frames between keys.</description>
    </key>
    <key name="onion-before" type="i">
      <range min="0" max="64"/>
      <default>2</default>
      <summary>Onion-skin ghosts before the playhead</summary>
      <description>How many earlier keys are drawn as ghosts behind the current pose.</description>
    </key>
    <key name="onion-after" type="i">
      <range min="0" max="64"/>
      <default>2</default>
      <summary>Onion-skin ghosts after the playhead</summary>
      <description>How many later keys are drawn as ghosts behind the current pose.</description>
    </key>
    <key name="onion-opacity" type="d">
      <range min="0" max="1"/>
      <default>0.35</default>
      <summary>Onion-skin opacity</summary>
      <description>Opacity of the nearest ghost; farther ghosts fade from it.</description>
    </key>
    <key name="onion-inbetweens" type="b">
      <default>true</default>
      <summary>Ghost the in-betweens</summary>
      <description>Also draw fainter ghosts at the playback frames between the ghosted keys.</description>
    </key>
    <key name="onion-whole-skeleton" type="b">
      <default>false</default>
      <summary>Ghost the whole skeleton</summary>
      <description>Draw ghosts of every bone rather than only of the selected bone and its children.</description>
    </key>
    <key name="autosave-interval" type="i">
      <range min="1" max="3600"/>
      <default>30</default>
      <summary>Autosave interval</summary>
      <description>Seconds between writes of unsaved changes to the recovery file.</description>
    </key>
    <key name="window-width" type="i">
      <range min="1" max="65535"/>
      <default>1280</default>
      <summary>Window width</summary>
      <description>Width of the main window when it is not maximized, in pixels.</description>
    </key>
    <key name="window-height" type="i">
      <range min="1" max="65535"/>
      <default>800</default>
      <summary>Window height</summary>
      <description>Height of the main window when it is not maximized, in pixels.</description>
    </key>
    <key name="window-maximized" type="b">
      <default>false</default>
      <summary>Window maximized</summary>
      <description>Whether the main window opens maximized.</description>
    </key>
    <key name="export-fps" type="d">
      <range min="0" max="1000"/>
      <default>0</default>
      <summary>Export resampling rate</summary>
      <description>Frames per second at which export resamples every track; 0 keeps the keys as they are.</description>
    </key>
    <key name="export-bake-fps" type="d">
      <range min="1" max="1000"/>
      <default>30</default>
      <summary>Export baking rate</summary>
      <description>Frames per second at which glTF export bakes segments that glTF cannot represent exactly (Euler, cubic, multi-turn).</description>
    </key>
    <key name="export-reduce-angle" type="d">
      <range min="0" max="180"/>
      <default>0</default>
      <summary>Key reduction angle tolerance</summary>
      <description>Degrees by which a reduced clip may differ from the original at any frame; 0 keeps every key.</description>
    </key>
    <key name="export-reduce-distance" type="d">
      <range min="0" max="1e9"/>
      <default>0</default>
      <summary>Key reduction distance tolerance</summary>
      <description>Distance in file units by which any joint of a reduced clip may move from the original; 0 means no bound.</description>
    </key>
    <key name="export-bvh-order" type="s">
      <choices>
        <choice value=""/>
        <choice value="XYZ"/>
        <choice value="XZY"/>
        <choice value="YZX"/>
        <choice value="YXZ"/>
        <choice value="ZXY"/>
        <choice value="ZYX"/>
        <choice value="XYX"/>
        <choice value="XZX"/>
        <choice value="YZY"/>
        <choice value="YXY"/>
        <choice value="ZXZ"/>
        <choice value="ZYZ"/>
        <choice value="rXYZ"/>
        <choice value="rXZY"/>
        <choice value="rYZX"/>
        <choice value="rYXZ"/>
        <choice value="rZXY"/>
        <choice value="rZYX"/>
        <choice value="rXYX"/>
        <choice value="rXZX"/>
        <choice value="rYZY"/>
        <choice value="rYXY"/>
        <choice value="rZXZ"/>
        <choice value="rZYZ"/>
      </choices>
      <default>''</default>
      <summary>BVH rotation order</summary>
      <description>The Euler order of every joint's channels in exported BVH files; empty keeps each bone's own order.</description>
    </key>
    <key name="export-gltf-skin" type="b">
      <default>false</default>
      <summary>Export a glTF skin</summary>
      <description>Add a skin and a simple bone mesh to exported glTF files, for viewers that only show meshes.</description>
    </key>
    <key name="export-last-format" type="s">
      <choices>
        <choice value="gltf"/>
        <choice value="glb"/>
        <choice value="bvh"/>
      </choices>
      <default>'gltf'</default>
      <summary>Last export format</summary>
      <description>The format the export dialog offers first: the one used last.</description>
    </key>
  </schema>
</schemalist>
