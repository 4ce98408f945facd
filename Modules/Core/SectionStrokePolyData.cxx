#include "SectionStrokePolyData.h"

#include "DocumentError.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

namespace geosketch
{
void sectionDocumentToPolyData(const SectionDocument& document, vtkPolyData* output)
{
  output->Initialize();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkStringArray> operation;
  operation->SetName("Operation");
  vtkNew<vtkIntArray> index;
  index->SetName("Stroke");
  const double z = document.section.depth;
  auto add = [&](const Polyline2& line, const char* op, int stroke)
  {
    if (line.empty())
      return;
    lines->InsertNextCell(static_cast<vtkIdType>(line.size()));
    for (const Point2& p : line)
      lines->InsertCellPoint(points->InsertNextPoint(p.x(), p.y(), z));
    operation->InsertNextValue(op);
    index->InsertNextValue(stroke);
  };
  for (std::size_t s = 0; s < document.strokes.size(); ++s)
  {
    const SectionStroke& st = document.strokes[s];
    const int k = static_cast<int>(s);
    if (st.op == SectionOp::Texture)
    {
      for (const Polyline2& guide : st.guides)
        add(guide, sectionOpName(st.op), k);
      continue;
    }
    add(st.points, sectionOpName(st.op), k);
    if (st.op == SectionOp::Fault)
      add(Polyline2{ st.forceFrom, st.forceTo }, "force", k);
  }
  output->SetPoints(points);
  output->SetLines(lines);
  output->GetCellData()->AddArray(operation);
  output->GetCellData()->AddArray(index);
  vtkNew<vtkStringArray> text;
  text->SetName("SectionDocument");
  text->InsertNextValue(formatSectionDocument(document));
  output->GetFieldData()->AddArray(text);
}

SectionDocument sectionDocumentFromPolyData(vtkPolyData* input, const std::string& name)
{
  auto* text = input ? vtkStringArray::SafeDownCast(input->GetFieldData()->GetAbstractArray("SectionDocument")) : nullptr;
  if (!text || text->GetNumberOfValues() != 1)
    throw DocumentError(name, "", "the input carries no section document (field data SectionDocument): connect a vtkSectionStrokeSource");
  return parseSectionDocument(text->GetValue(0), name);
}
}
