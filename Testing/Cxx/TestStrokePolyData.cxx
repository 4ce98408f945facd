// The strokes' polydata carries the whole document (StrokePolyData.h):
// every bundled map, and a map with a column and field data, made into
// polydata and read back is the same document (written as the same
// text), also through a .vtp file; polydata that breaks the document's
// rules is refused, naming the place.
#include "TestArguments.h"

#include "DocumentError.h"
#include "MapDocumentIO.h"
#include "StrokePolyData.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <cmath>
#include <iostream>
#include <string>

namespace
{
int check(bool ok, const std::string& what)
{
  if (!ok)
    std::cerr << "FAILED: " << what << "\n";
  return ok ? 0 : 1;
}

/// The message of the DocumentError that reading `pd` back throws ("" if none).
std::string refusal(vtkPolyData* pd)
{
  try
  {
    geosketch::mapDocumentFromPolyData(pd, "strokes");
  }
  catch (const geosketch::DocumentError& e)
  {
    return e.what();
  }
  return "";
}
}

int TestStrokePolyData(int argc, char* argv[])
{
  const TestArguments args(argc, argv);
  int failures = 0;
  std::vector<std::string> files;
  for (const char* name : { "fig09-anticline", "fig09-dome", "fig10-normal-fault", "fig10-reverse-fault",
         "fig11-unconformity-step3", "fig12-plunging-w", "fig13-plunging-v", "fig14-complex" })
    files.push_back(args.data + "/maps/" + name + ".json");
  for (const std::string& file : files)
  {
    const geosketch::MapDocument doc = geosketch::readMapDocument(file);
    vtkNew<vtkPolyData> pd;
    geosketch::mapDocumentToPolyData(doc, pd);
    const geosketch::MapDocument back = geosketch::mapDocumentFromPolyData(pd, file);
    failures += check(geosketch::formatMapDocument(back) == geosketch::formatMapDocument(doc), file + ": read back the same");
    const std::string vtp = args.temporary + "/TestStrokePolyData.vtp";
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(pd);
    writer->SetFileName(vtp.c_str());
    writer->Write();
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(vtp.c_str());
    reader->Update();
    failures += check(geosketch::formatMapDocument(geosketch::mapDocumentFromPolyData(reader->GetOutput(), vtp)) ==
        geosketch::formatMapDocument(doc),
      file + ": the same through .vtp");
  }

  // Everything a document holds: legend thicknesses, groups and times,
  // the column, observations.
  const geosketch::MapDocument full = geosketch::parseMapDocument(R"({"format": "geosketch-map/1",
    "map": {"bounds": [0, 0, 1000, 800], "top": 50, "bottom": -400, "base_rock": "Basement"},
    "rocks": [{"name": "A", "color": "#112233", "pattern": "shale", "thickness": 80}, {"name": "B"}],
    "strokes": [{"pen": "contact", "rock": "A", "side": "left", "zoom": 2.5, "points": [[0, 400], [1000, 420]], "time": [0, 0.5]},
                {"pen": "symbol", "group": 7, "points": [[100, 100], [120, 130]]},
                {"pen": "cut", "points": [[0, 0], [1000, 800]]}],
    "structures": [{"type": "dip-strike", "at": [300, 500], "dip": 30, "dip_direction": 90},
                   {"type": "normal-fault", "trace": [[500, 0], [500, 800]], "dip": 60, "hanging_wall": "right", "throw": 40},
                   {"type": "anticline", "trace": [[0, 200], [1000, 200]], "limb_dip": 25}],
    "column": [{"series": "Lower", "rocks": ["Basement", "A"]}, {"series": "Upper", "rocks": ["B"], "overlies": "Lower"}],
    "observations": {"contacts": [[100, 100, -50, "A"], [200, 150, -60, "A"]],
                     "orientations": [[300, 300, -20, 35, 120, "A"]]}})", "full.json");
  vtkNew<vtkPolyData> pd;
  geosketch::mapDocumentToPolyData(full, pd);
  failures += check(geosketch::formatMapDocument(geosketch::mapDocumentFromPolyData(pd, "full")) ==
      geosketch::formatMapDocument(full),
    "a full document read back the same");

  // A stroke appended in place (its cell and cell data), read without the
  // polydata's cells being built again.
  {
    vtkNew<vtkIdList> ids;
    for (double x : { 100.0, 900.0 })
      ids->InsertNextId(pd->GetPoints()->InsertNextPoint(x, 600, 50));
    pd->GetLines()->InsertNextCell(ids);
    vtkCellData* cd = pd->GetCellData();
    vtkStringArray::SafeDownCast(cd->GetAbstractArray("Pen"))->InsertNextValue("contact");
    vtkStringArray::SafeDownCast(cd->GetAbstractArray("Rock"))->InsertNextValue("B");
    vtkStringArray::SafeDownCast(cd->GetAbstractArray("Side"))->InsertNextValue("");
    cd->GetArray("Zoom")->InsertNextTuple1(std::nan(""));
    cd->GetArray("Group")->InsertNextTuple1(std::nan(""));
    cd->GetArray("Order")->InsertNextTuple1(3);
    pd->GetPointData()->GetArray("Time")->InsertNextTuple1(std::nan(""));
    pd->GetPointData()->GetArray("Time")->InsertNextTuple1(std::nan(""));
    pd->Modified();
    const geosketch::MapDocument grown = geosketch::mapDocumentFromPolyData(pd, "full");
    failures += check(grown.strokes.size() == 4 && grown.strokes[3].rock == std::string("B") &&
        grown.strokes[3].points.size() == 2 && grown.strokes[3].points[1].x() == 900,
      "an appended stroke is read");
  }

  // Refused, naming the place.
  {
    vtkNew<vtkPolyData> empty;
    failures += check(refusal(empty).find("MapBounds") != std::string::npos, "no MapBounds: " + refusal(empty));
    vtkNew<vtkPolyData> noBottom;
    geosketch::mapDocumentToPolyData(full, noBottom);
    noBottom->GetFieldData()->RemoveArray("MapBottom");
    failures += check(refusal(noBottom).find("MapBottom") != std::string::npos, "no MapBottom: " + refusal(noBottom));
    vtkNew<vtkPolyData> badStructure;
    geosketch::mapDocumentToPolyData(full, badStructure);
    vtkStringArray::SafeDownCast(badStructure->GetFieldData()->GetAbstractArray("Structures"))->SetValue(1, "{not json");
    failures += check(refusal(badStructure).find("Structures") != std::string::npos, "bad JSON: " + refusal(badStructure));
    vtkNew<vtkPolyData> badDip;
    geosketch::mapDocumentToPolyData(full, badDip);
    vtkStringArray::SafeDownCast(badDip->GetFieldData()->GetAbstractArray("Structures"))
      ->SetValue(0, R"({"type": "dip-strike", "at": [300, 500], "dip": 130, "dip_direction": 90})");
    failures += check(refusal(badDip).find("/structures/0/dip") != std::string::npos, "a dip out of range: " + refusal(badDip));
    vtkNew<vtkPolyData> badPen;
    geosketch::mapDocumentToPolyData(full, badPen);
    vtkStringArray::SafeDownCast(badPen->GetCellData()->GetAbstractArray("Pen"))->SetValue(1, "brush");
    failures += check(refusal(badPen).find("/strokes/1/pen") != std::string::npos, "an unknown pen: " + refusal(badPen));
  }
  return failures == 0 ? 0 : 1;
}
