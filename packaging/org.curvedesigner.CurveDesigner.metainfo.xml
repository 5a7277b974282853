<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.curvedesigner.CurveDesigner</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>GPL-3.0-or-later</project_license>
  <name>Curve Designer</name>
  <summary>Design spline curves by hand, exactly</summary>
  <developer_name>The Curve Designer developers</developer_name>
  <description>
    <p>
      Curve Designer is a CAD-style program for designing curves. Place control points, pick a
      curve kind and shape the curve by dragging points and tangent handles on a zoomable canvas;
      every edit can be undone.
    </p>
    <p>It offers the curves of a classic spline chapter and the two every designer expects:</p>
    <ul>
      <li>an interpolating polynomial and C2 function splines, natural or clamped;</li>
      <li>parametric natural cubic splines, open or closed, with uniform, chordal or centripetal knots;</li>
      <li>Hermite, Catmull-Rom and cardinal splines with local control;</li>
      <li>Bézier curves and B-splines.</li>
    </ul>
    <p>
      Every kind is drawn and exported as exact cubic Bézier pieces: SVG and PDF at true size, PNG,
      and DXF splines for CAD programs. A curvature comb helps judge fairness, and an equations
      panel shows the linear system behind the current curve as it changes.
    </p>
  </description>
  <launchable type="desktop-id">org.curvedesigner.CurveDesigner.desktop</launchable>
  <url type="homepage">https://curvedesigner.org/</url>
  <screenshots>
    <screenshot type="default">
      <caption>A clamped function spline and its linear system</caption>
      <image>https://curvedesigner.org/screenshots/main-window.png</image>
    </screenshot>
    <screenshot>
      <caption>Cardinal splines with their curvature combs</caption>
      <image>https://curvedesigner.org/screenshots/curvature-comb.png</image>
    </screenshot>
  </screenshots>
  <provides>
    <binary>curvedesigner</binary>
    <mediatype>application/x-curve-designer</mediatype>
  </provides>
  <categories>
    <category>Graphics</category>
    <category>Engineering</category>
  </categories>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-13">
      <description>
        <p>The first release: eight curve kinds, the designer window, project files, and export to SVG, PDF, PNG and DXF.</p>
      </description>
    </release>
  </releases>
</component>
