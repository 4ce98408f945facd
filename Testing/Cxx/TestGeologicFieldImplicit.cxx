// vtkGeologicFieldImplicit in a pipeline: the series function of the Fig. 10
// normal-fault map, taken from the model stage of the map pipeline
// (vtkGeologicModelFilter's output), drives vtkSampleFunction and
// vtkContourFilter; the
// contour at the base of Siltstone is the model's surface (checked against
// the kernel model), and it is offset by the fault's throw. The fault's own
// function contours to the fault plane through its trace.
#include "TestArguments.h"
#include "MapPipeline.h"
#include "vtkGeologicFieldImplicit.h"

#include "GeologicModel.h"
#include "MapDocumentIO.h"
#include "MapInterpretation.h"

#include "vtkContourFilter.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSampleFunction.h"

#include <cmath>
#include <iostream>
#include <random>

namespace
{
int check(bool ok, const std::string& what)
{
  if (!ok)
    std::cerr << "FAILED: " << what << "\n";
  return ok ? 0 : 1;
}
}

int TestGeologicFieldImplicit(int argc, char* argv[])
{
  const TestArguments args(argc, argv);
  const std::string file = args.data + "/maps/fig10-normal-fault.json";
  int failures = 0;

  MapPipeline pipeline(file, 10, 10, 5);
  pipeline.model->Update();
  vtkNew<vtkGeologicFieldImplicit> field;
  field->SetModelData(pipeline.model->GetOutput());
  field->SetSeries(0);
  failures += check(field->Update(), std::string("update: ") + field->GetLastError());
  failures += check(field->GetNumberOfRocks() == 4, "four rocks");
  failures += check(std::string(field->GetRockName(2)) == "Siltstone", "Siltstone is the third oldest");
  double bounds[6];
  field->GetModelBounds(bounds);
  failures += check(bounds[0] == 0 && bounds[1] == 1000 && bounds[4] == -400 && bounds[5] == 0, "model bounds");

  // The same numbers as the kernel's model.
  const geosketch::MapDocument doc = geosketch::readMapDocument(file);
  const geosketch::MapInterpretation in = geosketch::interpretMap(doc);
  const geosketch::GeologicModel model = geosketch::GeologicModel::build(doc, in);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 50; ++k)
  {
    double x[3] = { 1000 * u(rng), 1000 * u(rng), -400 * u(rng) };
    failures += check(field->EvaluateFunction(x) == model.seriesValue(0, geosketch::Point3(x[0], x[1], x[2])),
      "function equals the kernel model's");
  }

  vtkNew<vtkSampleFunction> sample;
  sample->SetImplicitFunction(field);
  sample->SetModelBounds(bounds);
  sample->SetSampleDimensions(41, 41, 33);
  sample->ComputeNormalsOff();
  vtkNew<vtkContourFilter> contour;
  contour->SetInputConnection(sample->GetOutputPort());
  const double iso = field->GetSurfaceValue(2);
  contour->SetValue(0, iso);
  contour->Update();
  vtkPolyData* surface = contour->GetOutput();
  failures += check(surface->GetNumberOfPoints() > 100, "the base of Siltstone is contoured");
  // On the contour the model changes from Shale to Siltstone; and the
  // hanging wall (north of the E-W fault) lies lower than the footwall.
  const int siltstone = model.rockIndex("Siltstone"), shale = model.rockIndex("Shale");
  int onContact = 0, probed = 0;
  double footZ = 0, hangZ = 0;
  int foot = 0, hang = 0;
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    double p[3];
    surface->GetPoint(i, p);
    if (p[2] > -5 || p[2] < -395)
      continue;
    ++probed;
    onContact += model.rockAt(geosketch::Point3(p[0], p[1], p[2] + 8)) == siltstone &&
      model.rockAt(geosketch::Point3(p[0], p[1], p[2] - 8)) == shale;
    if (std::abs(p[0] - 600) < 30 && p[1] < 350)
      footZ += p[2], ++foot;
    if (std::abs(p[0] - 600) < 30 && p[1] > 750)
      hangZ += p[2], ++hang;
  }
  failures += check(probed > 50 && onContact >= probed * 9 / 10, "contour points separate Shale and Siltstone");
  failures += check(foot > 0 && hang > 0, "contour points on both sides of the fault");
  if (foot > 0 && hang > 0)
    failures += check(hangZ / hang < footZ / foot - 20, "the hanging wall is lower");

  // The fault: its function is 0 on the trace at the map surface.
  vtkNew<vtkGeologicFieldImplicit> fault;
  fault->SetModelData(pipeline.model->GetOutput());
  fault->SetFault(2);
  double onTrace[3] = { 500, 500, 0 }, north[3] = { 500, 700, -10 }, south[3] = { 500, 300, -10 };
  failures += check(std::abs(fault->EvaluateFunction(onTrace)) < 1e-6, "fault function 0 on the trace");
  failures += check(fault->EvaluateFunction(north) > 0 && fault->EvaluateFunction(south) < 0,
    "hanging wall (north) positive");

  // The function follows the model: the map changed upstream (the fault's
  // throw doubled), the function is the new model's.
  {
    geosketch::MapDocument doubled = doc;
    doubled.structures[2].throwValue = 2 * (doc.structures[2].throwValue ? *doc.structures[2].throwValue : doc.defaultThrow());
    pipeline.strokes->SetDocumentText(geosketch::formatMapDocument(doubled).c_str());
    pipeline.model->Update();
    const geosketch::GeologicModel changed = geosketch::GeologicModel::build(doubled, geosketch::interpretMap(doubled));
    double x[3] = { 600, 800, -200 };
    failures += check(field->EvaluateFunction(x) == changed.seriesValue(0, geosketch::Point3(x[0], x[1], x[2])) &&
        field->EvaluateFunction(x) != model.seriesValue(0, geosketch::Point3(x[0], x[1], x[2])),
      "the function follows the model upstream");
  }

  // Bad input: an error naming the problem, the function 0.
  vtkNew<vtkGeologicFieldImplicit> bad;
  bad->GlobalWarningDisplayOff();
  failures += check(!bad->Update(), "no model data fails");
  failures += check(std::string(bad->GetLastError()).find("vtkGeologicModelFilter") != std::string::npos,
    "the error says what to connect");
  failures += check(bad->EvaluateFunction(onTrace) == 0.0, "a failed model is 0");
  vtkNew<vtkPolyData> plain;
  bad->SetModelData(plain);
  failures += check(!bad->Update() && std::string(bad->GetLastError()).find("carries no geologic model") != std::string::npos,
    "data without a model fails");
  vtkNew<vtkGeologicFieldImplicit> noFault;
  noFault->SetModelData(pipeline.model->GetOutput());
  noFault->SetFault(0); // a dip-strike
  failures += check(!noFault->Update() && std::string(noFault->GetLastError()).find("not a fault") != std::string::npos,
    "structure 0 is not a fault");
  return failures == 0 ? 0 : 1;
}
