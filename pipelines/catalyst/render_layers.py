# script-version: 2
# gsdem Catalyst script: the paper's Fig. 8 in situ. Every N steps it renders the flask cut open
# along its axis (the half nearer the camera removed), each element a true-size sphere coloured by
# its layer (the `layer` array: five equal-count layers from the heights at the end of the fill,
# bottom blue to top red, the GreenSand plugin's colours), the flask wall and plate behind with
# their cut edges in black (the plate is seen edge on), a legend, and the state in the caption
# above the flask; the view frames the flask once for the whole run (the bed and the plate's
# travel stay inside it), so the images of a run line up. Writes a PNG.
#
#   xvfb-run -a gsdem run SCENE --catalyst pipelines/catalyst/render_layers.py
#
# (rendering needs an X server: run under xvfb-run on a machine without a display.)
# Settings (environment, read when the script is loaded):
#   GSDEM_CATALYST_EVERY   steps between images (default 1000)
#   GSDEM_CATALYST_OUTPUT  folder of the images (default RUN_DIR/catalyst)
#   GSDEM_CATALYST_SIZE    image size "W H" in pixels (default "800 1000")
#   GSDEM_CATALYST_SPHERES how the elements are drawn: "impostors" (ParaView's Point Gaussian
#                          spheres, the default in one process: a quad per element) or "glyphs"
#                          (polygon spheres, the default on several ranks: opaque, so ParaView
#                          composites the ranks' images by depth. It composites Point Gaussian
#                          spheres region by region instead, and a sphere that crosses a region's
#                          face is cut along it.)
# Files: layers_SSSSSS.png (SSSSSS = solver step).
import os

from paraview.simple import *  # noqa: F401,F403
from paraview import catalyst, servermanager

EVERY = int(os.environ.get("GSDEM_CATALYST_EVERY", "1000"))
OUT = os.environ.get("GSDEM_CATALYST_OUTPUT",
                     os.path.join(os.environ.get("GSDEM_RUN_DIR", "."), "catalyst"))
SIZE = [int(v) for v in os.environ.get("GSDEM_CATALYST_SIZE", "800 1000").split()]
RANKS = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
SPHERES = os.environ.get("GSDEM_CATALYST_SPHERES", "glyphs" if RANKS > 1 else "impostors")
if SPHERES not in ("impostors", "glyphs"):
    raise ValueError("GSDEM_CATALYST_SPHERES: '%s' is neither impostors nor glyphs" % SPHERES)
# The GreenSand plugin's layer colours (vtkGreenSandLayers), bottom to top.
COLOURS = [(44, 123, 182), (77, 175, 74), (255, 217, 47), (253, 141, 60), (215, 25, 28)]

particles = TrivialProducer(registrationName="particles")
walls = TrivialProducer(registrationName="walls")

# Cut open: keep the half y >= 0, look at it from -y.
def cut(source):
    c = Clip(Input=source)
    c.ClipType = "Plane"
    c.ClipType.Origin = [0.0, 0.0, 0.0]
    c.ClipType.Normal = [0.0, 1.0, 0.0]
    c.Invert = 0  # keep the side the normal points to
    return c

cut_particles = cut(particles)
cut_walls = cut(walls)

view = CreateView("RenderView")
view.ViewSize = SIZE
view.OrientationAxesVisibility = 0
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
view.Background = [1.0, 1.0, 1.0]
view.CameraParallelProjection = 1

lut = GetColorTransferFunction("layer")
lut.InterpretValuesAsCategories = 1
# Listed top layer first, as a legend reads; layer is -1 during the fill (the layers are fixed
# at its end): sand colour until then.
annotations, colours = [], []
for k in reversed(range(len(COLOURS))):
    annotations += [str(k), "layer %d%s" % (k, " (top)" if k == len(COLOURS) - 1 else " (bottom)" if k == 0 else "")]
    colours += [c / 255.0 for c in COLOURS[k]]
lut.Annotations = annotations + ["-1", "filling (no layers yet)"]
lut.IndexedColors = colours + [0.80, 0.70, 0.52]

if SPHERES == "impostors":
    spheres = Show(cut_particles, view)
    spheres.SetRepresentationType("Point Gaussian")
    spheres.ShaderPreset = "Sphere"
    spheres.ScaleByArray = 1
    spheres.SetScaleArray = ["POINTS", "radius"]
    spheres.UseScaleFunction = 0
    spheres.GaussianRadius = 1.0
else:  # the glyph source's sphere has radius 0.5: scaled by twice the element's radius
    glyphs = Glyph(Input=cut_particles, GlyphType="Sphere", ScaleArray=["POINTS", "radius"], ScaleFactor=2.0,
                   GlyphMode="All Points", OrientationArray=["POINTS", "No orientation array"])
    glyphs.GlyphType.ThetaResolution = 16
    glyphs.GlyphType.PhiResolution = 12
    spheres = Show(glyphs, view)
    spheres.SetRepresentationType("Surface")
ColorBy(spheres, ("POINTS", "layer"))
spheres.LookupTable = lut

spheres.SetScalarBarVisibility(view, True)
bar = GetScalarBar(lut, view)
bar.Title = "layer"
bar.ComponentTitle = ""
bar.TitleColor = bar.LabelColor = [0.0, 0.0, 0.0]
bar.TitleFontSize = bar.LabelFontSize = max(10, SIZE[1] // 60)
bar.WindowLocation = "Upper Right Corner"

flask = Show(cut_walls, view)
flask.SetRepresentationType("Surface")
flask.ColorArrayName = ["POINTS", ""]
flask.AmbientColor = flask.DiffuseColor = [0.78, 0.78, 0.80]
# The cut's edges in black: the wall's two sides, the bottom and the plate, which the side
# view sees edge on (as a surface it would be invisible).
edges = Show(FeatureEdges(Input=ExtractSurface(Input=cut_walls), BoundaryEdges=1, FeatureEdges=0, NonManifoldEdges=0,
                          ManifoldEdges=0), view)
edges.ColorArrayName = ["POINTS", ""]
edges.AmbientColor = edges.DiffuseColor = [0.0, 0.0, 0.0]
edges.LineWidth = 3.0

label = Text(registrationName="label")
label_display = Show(label, view)
label_display.Color = [0.0, 0.0, 0.0]
label_display.FontSize = max(12, SIZE[1] // 45)
label_display.WindowLocation = "Upper Left Corner"  # above the flask: the frame leaves it room

png = CreateExtractor("PNG", view, registrationName="layers_png")
png.Trigger = "TimeStep"
png.Trigger.Frequency = EVERY
png.Writer.FileName = "layers_{timestep:06d}.png"
png.Writer.ImageResolution = SIZE

options = catalyst.Options()
options.ExtractsOutputDirectory = OUT
options.GlobalTrigger = "TimeStep"
options.GlobalTrigger.Frequency = EVERY


# The camera, set at the first image and kept: side view, z up, the flask's width and height (the
# bed and the plate's travel are inside it) in the lower part of the image, the caption's room
# above it, the legend's on the right.
_framed = False


def frame_the_flask():
    global _framed
    x0, x1, _, _, _, z1 = walls.GetDataInformation().GetBounds()
    z0 = -0.003
    caption = 0.16  # of the image's height, above the flask
    # Half the visible height: the flask's height below the caption, and 1.3 flask widths across.
    scale = max(0.5 * (z1 - z0) / (1 - caption), 0.65 * (x1 - x0) * SIZE[1] / float(SIZE[0]))
    zc = z1 + 2 * caption * scale - scale  # the flask's top at the caption's lower edge
    xc = 0.5 * (x0 + x1) + 0.12 * (x1 - x0)
    view.CameraFocalPoint = [xc, 0.0, zc]
    view.CameraPosition = [xc, -10.0 * (z1 - z0), zc]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraParallelScale = scale
    _framed = True


def catalyst_execute(info):
    walls.UpdatePipeline(info.time)
    particles.UpdatePipeline(info.time)
    if not _framed:
        frame_the_flask()
    fd = walls.GetClientSideObject().GetOutputDataObject(0).GetFieldData()
    phase = fd.GetAbstractArray("phase").GetValue(0)
    pressure = fd.GetArray("plate_pressure_Pa").GetValue(0)
    vf = fd.GetArray("void_fraction").GetValue(0)
    label.Text = "t = %.4f s  step %d  (%s)\nplate %.3g MPa, void fraction %.3f" % (
        info.time, info.timestep, phase, pressure / 1e6, vf)
