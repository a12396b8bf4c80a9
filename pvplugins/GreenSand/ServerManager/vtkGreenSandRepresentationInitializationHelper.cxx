#include "vtkGreenSandRepresentationInitializationHelper.h"

#include "vtkGreenSandLayers.h"

#include "vtkDataObject.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPVArrayInformation.h"
#include "vtkPVDataInformation.h"
#include "vtkPVXMLElement.h"
#include "vtkSMProperty.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxySelectionModel.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMTransferFunctionManager.h"
#include "vtkSMTransferFunctionProxy.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkGreenSandRepresentationInitializationHelper);

namespace
{
std::string Look(vtkPVXMLElement* xml)
{
  const char* look = xml ? xml->GetAttribute("look") : nullptr;
  return look ? look : "";
}

// The point array the spheres are coloured by: the look's `colour` (what the filter computed,
// e.g. coordination) when the data have it, else `layer`.
std::string ColourArray(vtkPVXMLElement* xml)
{
  const char* colour = xml ? xml->GetAttribute("colour") : nullptr;
  return colour ? colour : "layer";
}

// What the representation's input holds, or null.
vtkPVDataInformation* InputInformation(vtkSMProxy* repr)
{
  vtkSMPropertyHelper input(repr, "Input", /*quiet=*/true);
  auto* source = vtkSMSourceProxy::SafeDownCast(input.GetAsProxy());
  return source ? source->GetDataInformation(input.GetOutputPort()) : nullptr;
}

// The point array `name` of the representation's input, or null.
vtkPVArrayInformation* InputPointArray(vtkSMProxy* repr, const char* name)
{
  vtkPVDataInformation* info = InputInformation(repr);
  return info ? info->GetArrayInformation(name, vtkDataObject::POINT) : nullptr;
}

// The cell array `name` of the representation's input, or null.
vtkPVArrayInformation* InputCellArray(vtkSMProxy* repr, const char* name)
{
  vtkPVDataInformation* info = InputInformation(repr);
  return info ? info->GetArrayInformation(name, vtkDataObject::CELL) : nullptr;
}

// The active view, or null.
vtkSMProxy* ActiveView(vtkSMSessionProxyManager* pxm)
{
  vtkSMProxySelectionModel* active = pxm ? pxm->GetSelectionModel("ActiveView") : nullptr;
  return active ? active->GetCurrentProxy() : nullptr;
}

// Sets a property only if nobody set it since the proxy was created (a user's choice wins).
class Setter
{
  vtkSMProxy* Proxy;
  vtkMTimeType Since;

public:
  Setter(vtkSMProxy* proxy, vtkMTimeType since)
    : Proxy(proxy)
    , Since(since)
  {
  }
  bool Free(const char* name) const
  {
    vtkSMProperty* p = this->Proxy->GetProperty(name);
    return p && p->GetMTime() <= this->Since;
  }
  template <class T>
  void Set(const char* name, T value) const
  {
    if (this->Free(name))
    {
      vtkSMPropertyHelper(this->Proxy, name).Set(value);
    }
  }
  void Set(const char* name, const double rgb[3]) const
  {
    if (this->Free(name))
    {
      vtkSMPropertyHelper(this->Proxy, name).Set(rgb, 3);
    }
  }
  void PointArray(const char* name, const char* array) const { this->Array(name, vtkDataObject::POINT, array); }
  void Array(const char* name, int association, const char* array) const
  {
    if (this->Free(name))
    {
      vtkSMPropertyHelper(this->Proxy, name).SetInputArrayToProcess(association, array);
    }
  }
};

// The layer colour map: categories -1 (the fill, before the layers exist) and 0..n-1, listed
// from the top layer down so that a legend reads as the bed does.
void SetLayerColours(vtkSMProxy* lut, int n)
{
  std::vector<std::string> annotations;
  std::vector<double> colours;
  for (int k = n - 1; k >= -1; --k)
  {
    annotations.push_back(std::to_string(k));
    annotations.push_back(k < 0 ? std::string("during the fill")
                                : "layer " + std::to_string(k) +
                                  (k == 0 ? " (bottom)" : k == n - 1 ? " (top)" : ""));
    unsigned char rgb[3] = { 128, 128, 128 };
    if (k >= 0)
    {
      vtkGreenSandLayers::LayerColour(k, rgb);
    }
    for (unsigned char c : rgb)
    {
      colours.push_back(c / 255.0);
    }
  }
  vtkSMPropertyHelper(lut, "IndexedLookup").Set(1); // "Interpret Values As Categories"
  vtkSMPropertyHelper names(lut, "Annotations");
  names.SetNumberOfElements(static_cast<unsigned int>(annotations.size()));
  for (unsigned int k = 0; k < annotations.size(); ++k)
  {
    names.Set(k, annotations[k].c_str());
  }
  vtkSMPropertyHelper(lut, "IndexedColors").Set(colours.data(), static_cast<unsigned int>(colours.size()));
  lut->UpdateVTKObjects();
}

// The wall kinds of the walls' cell array `wall` (docs/output.md: 0 bottom, 1 side, 2 plate,
// 3 pattern): the flask light grey and see-through, the plate steel grey and the patterns wood,
// both solid, so that the plate shows where it presses on the bed. A colour map of four bands over
// -0.5..3.5 with an opacity by band (ParaView maps opacities for surfaces only in this mode, not
// for categories).
void SetWallColours(vtkSMProxy* lut)
{
  const double rgb[] = { -0.5, 0.75, 0.75, 0.78, 1.5, 0.75, 0.75, 0.78, 1.5, 0.40, 0.43, 0.48, 2.5, 0.40, 0.43, 0.48,
    2.5, 0.80, 0.62, 0.42, 3.5, 0.80, 0.62, 0.42 };
  vtkSMPropertyHelper(lut, "IndexedLookup").Set(0);
  vtkSMPropertyHelper(lut, "RGBPoints").Set(rgb, 24);
  vtkSMPropertyHelper(lut, "Discretize").Set(1);
  vtkSMPropertyHelper(lut, "NumberOfTableValues").Set(4);
  vtkSMPropertyHelper(lut, "AutomaticRescaleRangeMode").Set(-1);  // "Never": the kinds stay put
  const char* annotations[] = { "0", "bottom", "1", "side", "2", "plate", "3", "pattern" };
  vtkSMPropertyHelper names(lut, "Annotations");
  names.SetNumberOfElements(8);
  for (unsigned int k = 0; k < 8; ++k)
  {
    names.Set(k, annotations[k]);
  }
  vtkSMPropertyHelper(lut, "EnableOpacityMapping").Set(1);
  if (vtkSMProxy* opacity = vtkSMPropertyHelper(lut, "ScalarOpacityFunction").GetAsProxy())
  {
    const double points[] = { -0.5, 0.2, 0.5, 0, 1.5, 0.2, 0.5, 0, 1.5001, 1, 0.5, 0, 3.5, 1, 0.5, 0 };
    vtkSMPropertyHelper(opacity, "Points").Set(points, 16);
    opacity->UpdateVTKObjects();
  }
  lut->UpdateVTKObjects();
}

// One number format on the colour bar, its range's ends as its ticks (ParaView's default writes
// the ends as 8.0e-01 beside ticks of 0.7): the look's `format`, e.g. %-#.2f.
void SetBarFormat(vtkSMProxy* lut, vtkSMProxy* view, const char* format)
{
  vtkSMProxy* bar = format ? vtkSMTransferFunctionProxy::FindScalarBarRepresentation(lut, view) : nullptr;
  if (!bar)
  {
    return;
  }
  vtkSMPropertyHelper(bar, "AutomaticLabelFormat").Set(0);
  vtkSMPropertyHelper(bar, "LabelFormat").Set(format);
  vtkSMPropertyHelper(bar, "RangeLabelFormat").Set(format);
  bar->UpdateVTKObjects();
}

// The compaction chart's axes titled, in the chart view it is shown in: the active one, or else
// a chart view with nothing in it yet (a representation does not know its view before it is
// added to it); a title someone gave is kept.
void TitleCompactionAxes(vtkSMSessionProxyManager* pxm)
{
  if (!pxm)
  {
    return;
  }
  vtkSMProxy* chart = ActiveView(pxm);
  if (!chart || std::strcmp(chart->GetXMLName(), "XYChartView") != 0)
  {
    chart = nullptr;
    for (int k = 0, n = static_cast<int>(pxm->GetNumberOfProxies("views")); k < n && !chart; ++k)
    {
      vtkSMProxy* view = pxm->GetProxy("views", pxm->GetProxyName("views", k));
      if (view && std::strcmp(view->GetXMLName(), "XYChartView") == 0 &&
        vtkSMPropertyHelper(view, "Representations").GetNumberOfElements() == 0)
      {
        chart = view;
      }
    }
  }
  if (!chart)
  {
    return;
  }
  const char* titles[][2] = { { "BottomAxisTitle", "plate pressure (MPa)" }, { "LeftAxisTitle", "void fraction" } };
  for (const auto& title : titles)
  {
    const char* now = vtkSMPropertyHelper(chart, title[0]).GetAsString();
    if (!now || !*now)
    {
      vtkSMPropertyHelper(chart, title[0]).Set(title[1]);
    }
  }
  chart->UpdateVTKObjects();
}

// A render view that still has ParaView's first camera (looking down -z, y up) is turned to a
// side view with z up: a flask is seen from the side, a little from above.
void SideView(vtkSMSessionProxyManager* pxm)
{
  vtkSMProxy* view = ActiveView(pxm);
  if (!view || !view->GetProperty("CameraViewUp") || !view->GetProperty("CameraPosition"))
  {
    return;
  }
  double pos[3], focal[3], up[3];
  vtkSMPropertyHelper(view, "CameraPosition").Get(pos, 3);
  vtkSMPropertyHelper(view, "CameraFocalPoint").Get(focal, 3);
  vtkSMPropertyHelper(view, "CameraViewUp").Get(up, 3);
  const bool looks_down_z = pos[0] == focal[0] && pos[1] == focal[1] && pos[2] > focal[2];
  if (!looks_down_z || up[0] != 0 || up[1] != 1 || up[2] != 0)
  {
    return;
  }
  // From a little above (15 degrees), so that the bed's top and the plate on it are seen.
  const double distance = pos[2] - focal[2], elevation = 15 * M_PI / 180;
  const double side[3] = { focal[0], focal[1] - distance * std::cos(elevation),
    focal[2] + distance * std::sin(elevation) };
  const double z_up[3] = { 0, 0, 1 };
  vtkSMPropertyHelper(view, "CameraPosition").Set(side, 3);
  vtkSMPropertyHelper(view, "CameraViewUp").Set(z_up, 3);
  view->UpdateVTKObjects();
}
}

void vtkGreenSandRepresentationInitializationHelper::PostInitializeProxy(
  vtkSMProxy* proxy, vtkPVXMLElement* xml, vtkMTimeType ts)
{
  const Setter set(proxy, ts);
  const std::string look = Look(xml);
  if (look == "spheres" && InputPointArray(proxy, "radius"))
  {
    set.Set("Representation", "Point Gaussian");
    set.Set("ShaderPreset", "Sphere");
    set.Set("ScaleByArray", 1);
    set.PointArray("SetScaleArray", "radius");
    set.Set("UseScaleFunction", 0);
    set.Set("GaussianRadius", 1.0); // radius x 1: true size
    const std::string colour = ColourArray(xml);
    if (InputPointArray(proxy, colour.c_str()))
    {
      set.PointArray("ColorArrayName", colour.c_str());
    }
    else if (InputPointArray(proxy, "layer"))
    {
      set.PointArray("ColorArrayName", "layer");
    }
  }
  else if (look == "voxels")
  {
    // Void Fraction's voxels: the slice through the flask's axis (y = 0, the grid's middle),
    // seen from the side, coloured by the void fraction.
    set.Set("Representation", "Slice");
    set.Set("SliceMode", 7); // XZ Plane
    if (vtkPVDataInformation* info = InputInformation(proxy))
    {
      const int* extent = info->GetExtent();
      set.Set("Slice", std::max(0, (extent[3] - extent[2]) / 2));
    }
    set.Array("ColorArrayName", vtkDataObject::CELL, ColourArray(xml).c_str());
  }
  else if (look == "surface" && InputCellArray(proxy, ColourArray(xml).c_str()))
  {
    // Mold Hardness: the surface coloured by what it computed.
    set.Array("ColorArrayName", vtkDataObject::CELL, ColourArray(xml).c_str());
  }
  else if (look == "walls")
  {
    const double grey[3] = { 0.75, 0.75, 0.78 };
    set.Set("Opacity", 0.25);
    set.Set("AmbientColor", grey);
    set.Set("DiffuseColor", grey);
    if (InputCellArray(proxy, "wall"))
    {
      set.Array("ColorArrayName", vtkDataObject::CELL, "wall");
    }
  }
  else if (look == "compaction")
  {
    set.Set("UseIndexForXAxis", 0);
    set.Set("XArrayName", "plate_pressure_MPa");
    if (set.Free("SeriesVisibility"))
    {
      // Every column named (one not named would be added visible): the void fraction only.
      const char* series[] = { "void_fraction", "plate_pressure_MPa", "bottom_pressure_MPa",
        "side_pressure_MPa", "plate_z_mm", "time_s" };
      vtkSMPropertyHelper visible(proxy, "SeriesVisibility");
      visible.SetNumberOfElements(2 * 6);
      for (unsigned int k = 0; k < 6; ++k)
      {
        visible.Set(2 * k, series[k]);
        visible.Set(2 * k + 1, k == 0 ? "1" : "0");
      }
    }
  }
  proxy->UpdateVTKObjects();
}

void vtkGreenSandRepresentationInitializationHelper::RegisterProxy(
  vtkSMProxy* proxy, vtkPVXMLElement* xml)
{
  const std::string look = Look(xml);
  vtkSMSessionProxyManager* pxm = proxy->GetSessionProxyManager();
  vtkSMPropertyHelper colour(proxy, "ColorArrayName", /*quiet=*/true);
  const char* array = colour.GetInputArrayNameToProcess();
  vtkNew<vtkSMTransferFunctionManager> luts;
  if (look == "compaction")
  {
    TitleCompactionAxes(pxm);
    return;
  }
  if (look == "walls" && array && std::strcmp(array, "wall") == 0)
  {
    if (vtkSMProxy* lut = luts->GetColorTransferFunction("wall", pxm))
    {
      SetWallColours(lut);
      vtkSMPropertyHelper(proxy, "LookupTable").Set(lut);
      vtkSMPropertyHelper(proxy, "Opacity").Set(1.0);  // the kinds' opacities instead
      proxy->UpdateVTKObjects();
    }
    return;
  }
  if (look != "spheres" && look != "voxels" && look != "surface")
  {
    return;
  }
  SideView(pxm);
  vtkPVArrayInformation* layer = InputPointArray(proxy, "layer");
  if (array && std::strcmp(array, "layer") != 0 && ColourArray(xml) == array)
  {
    // What the filter computed (coordination, the void fraction, the hardness): its own colour
    // map over its range, with its bar in one number format.
    vtkSMProxy* lut = luts->GetColorTransferFunction(array, pxm);
    if (lut)
    {
      vtkSMPropertyHelper(proxy, "LookupTable").Set(lut);
      proxy->UpdateVTKObjects();
      vtkSMPVRepresentationProxy::RescaleTransferFunctionToDataRange(proxy, false, true);
      if (vtkSMProxy* view = ActiveView(pxm))
      {
        vtkSMPVRepresentationProxy::SetScalarBarVisibility(proxy, view, true);
        SetBarFormat(lut, view, xml->GetAttribute("format"));
      }
    }
    return;
  }
  if (!layer || !array || std::strcmp(array, "layer") != 0)
  {
    return;
  }
  // As many layers as the data have (the solver's output.layers, Layer Colouring's count).
  const int n = std::max(1, static_cast<int>(std::lround(layer->GetComponentRange(0)[1])) + 1);
  vtkSMProxy* lut = luts->GetColorTransferFunction("layer", pxm);
  if (!lut)
  {
    return;
  }
  SetLayerColours(lut, n);
  vtkSMPropertyHelper(proxy, "LookupTable").Set(lut);
  proxy->UpdateVTKObjects();
}

void vtkGreenSandRepresentationInitializationHelper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
