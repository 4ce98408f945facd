/**
 * @class   vtkLithologyPatternSource
 * @brief   a generated rock pattern tile (lithology.md) as an RGB image
 *
 * The tile of one of the lithology patterns of ../shared/spec/lithology.md
 * (sandstone, shale, limestone, ...) on a background colour: a Size x Size
 * vtkImageData of unsigned char RGB point scalars, tileable, ready for a
 * vtkTexture with RepeatOn. An unknown Pattern makes the request fail with
 * the list of known names (GetLastError()).
 */
#ifndef vtkLithologyPatternSource_h
#define vtkLithologyPatternSource_h

#include "GeoSketchLayerCakeModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <string> // For std::string

class GEOSKETCHLAYERCAKE_EXPORT vtkLithologyPatternSource : public vtkImageAlgorithm
{
public:
  static vtkLithologyPatternSource* New();
  vtkTypeMacro(vtkLithologyPatternSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The pattern's name (default "sandstone"). */
  vtkSetStdStringFromCharMacro(Pattern);
  vtkGetCharFromStdStringMacro(Pattern);
  ///@}

  ///@{
  /** The background colour, RGB in [0, 1] (default a light sand). */
  vtkSetVector3Macro(Color, double);
  vtkGetVector3Macro(Color, double);
  ///@}

  ///@{
  /** Pixels along each side of the tile (default 128, at least 16). */
  vtkSetClampMacro(Size, int, 16, 4096);
  vtkGetMacro(Size, int);
  ///@}

  /** The message of the last failure ("" after a successful update). */
  const char* GetLastError() { return this->LastError.c_str(); }

protected:
  vtkLithologyPatternSource();
  ~vtkLithologyPatternSource() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string Pattern = "sandstone";
  double Color[3] = { 0.93, 0.82, 0.55 };
  int Size = 128;
  std::string LastError;

private:
  vtkLithologyPatternSource(const vtkLithologyPatternSource&) = delete;
  void operator=(const vtkLithologyPatternSource&) = delete;
};

#endif
