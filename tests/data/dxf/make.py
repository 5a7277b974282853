#!/usr/bin/python3
"""Makes the DXF test files with ezdxf (Debian's python3-ezdxf, 0.18.1 made the committed ones):
run it here. tests/io/tst_dxf_import.cpp checks what each holds."""
import math
import ezdxf
from ezdxf.math import Vec3

# An R2018 drawing in millimetres: every entity the importer reads, layers with colours,
# lineweights and states, a block placed twice, text to be reported.
doc = ezdxf.new("R2018", setup=False)
doc.header["$INSUNITS"] = 4
doc.header["$MEASUREMENT"] = 1
layers = doc.layers
layers.add("Outline", color=1, lineweight=50)            # red, 0.50 mm
layers.add("Truecolor", color=5).rgb = (0x1F, 0x77, 0xB4)  # true colour on the layer
layers.add("Off", color=3).off()
layers.add("Frozen", color=3).freeze()
layers.add("Locked", color=4).lock()
layers.add("Notes", color=7)
msp = doc.modelspace()
msp.add_line((0, 0), (100, 0), dxfattribs={"layer": "Outline"})
msp.add_arc((50, 50), 20, 0, 90, dxfattribs={"layer": "Outline"})
msp.add_circle((150, 50), 10, dxfattribs={"layer": "Truecolor"})
e = msp.add_ellipse((0, 100), major_axis=(30, 0), ratio=0.5, start_param=0, end_param=math.pi, dxfattribs={"layer": "Outline"})
msp.add_ellipse((100, 100), major_axis=(0, 20), ratio=0.25, dxfattribs={"layer": "Outline", "true_color": 0x336699})
# a closed polyline: a 40 × 20 slot, two straight sides and two half circles (bulge 1)
msp.add_lwpolyline([(0, 150, 0, 0, 0), (40, 150, 0, 0, 1), (40, 170, 0, 0, 0), (0, 170, 0, 0, 1)], format="xyseb",
                   close=True, dxfattribs={"layer": "Outline", "lineweight": 35})
msp.add_polyline3d([(0, 200, 0), (10, 210, 5), (20, 200, 10)], dxfattribs={"layer": "Outline"})
# a clamped cubic spline from its control points, a rational quadratic (a quarter circle of radius 10), a fit-point spline
msp.add_open_spline([(0, 250), (10, 270), (30, 270), (40, 250), (60, 240)], degree=3, dxfattribs={"layer": "Outline"})
w = math.sqrt(0.5)
msp.add_rational_spline([(110, 250), (110, 260), (100, 260)], [1, w, 1], degree=2, dxfattribs={"layer": "Outline"})
msp.add_spline([(150, 250), (160, 260), (170, 250), (180, 260)], dxfattribs={"layer": "Outline"})
# an arc seen from below (extrusion 0, 0, -1): its centre's x is mirrored in the world
msp.add_arc((20, 300), 5, 0, 180, dxfattribs={"layer": "Outline", "extrusion": (0, 0, -1)})
msp.add_line((0, 320), (10, 320), dxfattribs={"layer": "Off"})
msp.add_line((0, 330), (10, 330), dxfattribs={"layer": "Frozen"})
msp.add_line((0, 340), (10, 340), dxfattribs={"layer": "Locked"})
msp.add_text("Curve Designer", dxfattribs={"layer": "Notes", "insert": (0, 360)})
msp.add_text("again", dxfattribs={"layer": "Notes", "insert": (0, 370)})
block = doc.blocks.new("TICK", base_point=(5, 0))
block.add_line((0, 0), (10, 0), dxfattribs={"layer": "0", "color": 0})  # BYBLOCK colour, on the insert's layer
msp.add_blockref("TICK", (200, 0), dxfattribs={"layer": "Outline", "color": 3, "rotation": 90, "xscale": 2, "yscale": 2})
msp.add_blockref("TICK", (200, 50), dxfattribs={"layer": "Notes"})
doc.saveas("shapes-r2018.dxf")

# An R2000 drawing in inches: a polyline turning clockwise (negative bulge) and a circle.
doc = ezdxf.new("R2000", setup=False)
doc.header["$INSUNITS"] = 1
doc.header["$MEASUREMENT"] = 0
msp = doc.modelspace()
msp.add_lwpolyline([(0, 0, -0.5), (2, 0, 0), (2, 1, 0)], format="xyb", dxfattribs={"color": 2})
msp.add_circle((5, 5), 0.5)
doc.saveas("inches-r2000.dxf")

# An R12 drawing (no units in its header): an old-style 2-D POLYLINE with a bulge.
doc = ezdxf.new("R12", setup=False)
msp = doc.modelspace()
p = msp.add_polyline2d([(0, 0), (20, 0), (20, 10)], dxfattribs={"color": 2})
p.vertices[0].dxf.bulge = 1
doc.saveas("polyline-r12.dxf")
