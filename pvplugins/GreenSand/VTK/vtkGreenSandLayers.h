/**
 * @class vtkGreenSandLayers
 * @brief Colours a packing in N horizontal layers fixed at a reference time step.
 *
 * Each particle is put in one of NumberOfLayers layers (default 5, as the paper's Fig. 8) by
 * its centre height at the reference time step: on a gsdem run the first output at or after the
 * end of the fill (ReferenceAtFillEnd, default on: the layers the paper colours, once the sand is
 * in), else ReferenceTimeIndex (0 = the first; -1 = the last), layers of equal particle count
 * (default) or of equal height. The filter asks
 * its input for the reference step itself (a second pass through the pipeline), remembers the
 * layer of each `id`, and at every other time gives each particle the layer its id had at the
 * reference: the layers follow the sand as it is squeezed. Without an `id` array the point
 * index is used. Layer 0 is the bottom one; particles absent at the reference get -1.
 *
 * Adds point data `layer` (int) and `layer_colour` (3 x unsigned char, the categorical colours
 * of LayerColour(); shown as is with "Map Scalars" off), and field data `layer_boundaries_z_m`
 * (N + 1 heights at the reference) and `layer_reference_time`.
 * Works on a vtkPolyData or on a composite data set (the run reader's multiblock): every leaf
 * with the id array is coloured, other leaves pass through.
 */
#ifndef vtkGreenSandLayers_h
#define vtkGreenSandLayers_h

#include "GreenSandVTKModule.h"
#include "vtkPassInputTypeAlgorithm.h"

#include <memory>

class GREENSANDVTK_EXPORT vtkGreenSandLayers : public vtkPassInputTypeAlgorithm
{
public:
  static vtkGreenSandLayers* New();
  vtkTypeMacro(vtkGreenSandLayers, vtkPassInputTypeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Modes
  {
    EQUAL_COUNT = 0,
    EQUAL_HEIGHT = 1
  };

  vtkSetClampMacro(NumberOfLayers, int, 1, 1000);
  vtkGetMacro(NumberOfLayers, int);

  vtkSetClampMacro(LayerMode, int, EQUAL_COUNT, EQUAL_HEIGHT);
  vtkGetMacro(LayerMode, int);

  /// Index into the input's time steps; -1 is the last. Ignored for data without time, and for a
  /// gsdem run with ReferenceAtFillEnd.
  vtkSetMacro(ReferenceTimeIndex, int);
  vtkGetMacro(ReferenceTimeIndex, int);

  /// The reference at the first output at or after the end of the fill, when the input says when
  /// that was (the gsdem run reader's FILL_END_TIME). Default on.
  vtkSetMacro(ReferenceAtFillEnd, bool);
  vtkGetMacro(ReferenceAtFillEnd, bool);
  vtkBooleanMacro(ReferenceAtFillEnd, bool);

  vtkSetStringMacro(IdArrayName);
  vtkGetStringMacro(IdArrayName);

  /// RGB (0..255) of layer k: five fixed colours for the paper's five layers, then repeats.
  static void LayerColour(int layer, unsigned char rgb[3]);

protected:
  vtkGreenSandLayers();
  ~vtkGreenSandLayers() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  // When the fill ended (s), from a gsdem run reader up the pipeline; NaN without one.
  double FillEndUpstream();

  int NumberOfLayers = 5;
  int LayerMode = EQUAL_COUNT;
  int ReferenceTimeIndex = 0;
  bool ReferenceAtFillEnd = true;
  char* IdArrayName = nullptr;

private:
  vtkGreenSandLayers(const vtkGreenSandLayers&) = delete;
  void operator=(const vtkGreenSandLayers&) = delete;

  struct Reference;
  std::unique_ptr<Reference> Ref; // layer by id at the reference step, once computed
  bool ReferencePass = false;     // true while the pipeline is producing the reference step
  vtkMTimeType RefBuiltAt = 0;    // this->GetMTime() when Ref was computed
};

#endif
