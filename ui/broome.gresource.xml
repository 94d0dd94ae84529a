<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<gresources>
  <gresource prefix="/io/github/broome/Broome">
    <file preprocess="xml-stripblanks">broome-window.ui</file>
    <file preprocess="xml-stripblanks">broome-quad-view.ui</file>
    <file preprocess="xml-stripblanks">broome-viewport.ui</file>
    <file preprocess="xml-stripblanks">broome-outliner.ui</file>
    <file preprocess="xml-stripblanks">broome-bone-properties.ui</file>
    <file preprocess="xml-stripblanks">broome-euler-fields.ui</file>
    <file preprocess="xml-stripblanks">broome-keyframe-dialog.ui</file>
    <file preprocess="xml-stripblanks">broome-pose-panel.ui</file>
    <file preprocess="xml-stripblanks">broome-playback.ui</file>
    <file preprocess="xml-stripblanks">broome-clip-chooser.ui</file>
    <file preprocess="xml-stripblanks">broome-export-dialog.ui</file>
    <file preprocess="xml-stripblanks">broome-preferences.ui</file>
    <!-- GtkApplication adds win.show-help-overlay (Ctrl+?) for this path by itself. -->
    <file preprocess="xml-stripblanks" alias="gtk/help-overlay.ui">help-overlay.ui</file>
    <!-- GtkApplication looks up icons under icons/ too: the About dialog has its logo also
         when Broome runs from the build tree, without the icon installed. -->
    <file preprocess="xml-stripblanks" alias="icons/scalable/apps/io.github.broome.Broome.svg">../data/icons/hicolor/scalable/apps/io.github.broome.Broome.svg</file>
    <file>style.css</file>
    <file>shaders/grid.vert.glsl</file>
    <file>shaders/grid.frag.glsl</file>
    <file>shaders/mesh.vert.glsl</file>
    <file>shaders/mesh.frag.glsl</file>
    <file>shaders/line.vert.glsl</file>
    <file>shaders/line.frag.glsl</file>
    <file>shaders/joint.vert.glsl</file>
    <file>shaders/joint.frag.glsl</file>
  </gresource>
</gresources>
