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

// A render view that still has ParaView's first camera (looking down -z, y up) is turned to a
// side view with z up: a flask is seen from the side.
void SideView(vtkSMSessionProxyManager* pxm)
{
  vtkSMProxySelectionModel* active = pxm ? pxm->GetSelectionModel("ActiveView") : nullptr;
  vtkSMProxy* view = active ? active->GetCurrentProxy() : nullptr;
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
  const double distance = pos[2] - focal[2];
  const double side[3] = { focal[0], focal[1] - distance, focal[2] };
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
  else if (look == "walls")
  {
    const double grey[3] = { 0.75, 0.75, 0.78 };
    set.Set("Opacity", 0.25);
    set.Set("AmbientColor", grey);
    set.Set("DiffuseColor", grey);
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
  if (look != "spheres" && look != "voxels")
  {
    return;
  }
  SideView(proxy->GetSessionProxyManager());
  vtkSMPropertyHelper colour(proxy, "ColorArrayName", /*quiet=*/true);
  const char* array = colour.GetInputArrayNameToProcess();
  vtkPVArrayInformation* layer = InputPointArray(proxy, "layer");
  if (array && std::strcmp(array, "layer") != 0 && ColourArray(xml) == array)
  {
    // What the filter computed (coordination, the void fraction): its own colour map over its
    // range, with its bar.
    vtkNew<vtkSMTransferFunctionManager> luts;
    vtkSMProxy* lut = luts->GetColorTransferFunction(array, proxy->GetSessionProxyManager());
    if (lut)
    {
      vtkSMPropertyHelper(proxy, "LookupTable").Set(lut);
      proxy->UpdateVTKObjects();
      vtkSMPVRepresentationProxy::RescaleTransferFunctionToDataRange(proxy, false, true);
      vtkSMProxySelectionModel* active = proxy->GetSessionProxyManager()->GetSelectionModel("ActiveView");
      if (vtkSMProxy* view = active ? active->GetCurrentProxy() : nullptr)
      {
        vtkSMPVRepresentationProxy::SetScalarBarVisibility(proxy, view, true);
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
  vtkNew<vtkSMTransferFunctionManager> luts;
  vtkSMProxy* lut = luts->GetColorTransferFunction("layer", proxy->GetSessionProxyManager());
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
