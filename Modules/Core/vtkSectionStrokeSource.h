/**
 * @class   vtkSectionStrokeSource
 * @brief   a geosketch-section/1 document as stroke polydata
 *
 * vtkSectionStrokeSource reads a section sketch document (FileName, or
 * DocumentText with FileName naming it in errors) and produces its strokes
 * as polydata (SectionStrokePolyData.h): one polyline per stroke on the
 * section's face at z = depth, cell data `Operation` and `Stroke`, and the
 * whole document in field data `SectionDocument`, which the layer cake
 * downstream (vtkLayerCakeSource's input) reads. ParaView's "GeoSketch
 * Section Reader".
 *
 * A document that breaks the specification makes the request fail with an
 * error naming the file and the JSON pointer (GetLastError()).
 */
#ifndef vtkSectionStrokeSource_h
#define vtkSectionStrokeSource_h

#include "GeoSketchCoreModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // For std::string

class GEOSKETCHCORE_EXPORT vtkSectionStrokeSource : public vtkPolyDataAlgorithm
{
public:
  static vtkSectionStrokeSource* New();
  vtkTypeMacro(vtkSectionStrokeSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The section sketch document to read. */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /** The document itself, as JSON text (read instead of the file when set). */
  vtkSetStdStringFromCharMacro(DocumentText);
  vtkGetCharFromStdStringMacro(DocumentText);
  ///@}

  /** Whether the file is a section sketch (JSON whose `format` is geosketch-section/...): 1, else 0. */
  static int CanReadFile(const char* fileName);

  /** The message of the last failure ("" after a successful update). */
  const char* GetLastError() { return this->LastError.c_str(); }

protected:
  vtkSectionStrokeSource();
  ~vtkSectionStrokeSource() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  std::string DocumentText;
  std::string LastError;

private:
  vtkSectionStrokeSource(const vtkSectionStrokeSource&) = delete;
  void operator=(const vtkSectionStrokeSource&) = delete;
};

#endif
