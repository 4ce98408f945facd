#include "vtkLayerCakeSource.h"

#include "SectionStrokePolyData.h"

#include "DocumentError.h"
#include "LayerSolids.h"
#include "LithologyPatterns.h"
#include "ProjectedDrawings.h"
#include "RockColors.h"
#include "SMPParallelFor.h"
#include "SectionDocument.h"
#include "SectionMesh.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkLayerCakeSource);

struct vtkLayerCakeSource::Internals
{
  geosketch::LayerCakeModel model;
  std::vector<int> blocksPerLayer;
  geosketch::AngleDistortion distortion;
  bool built = false;
};

vtkLayerCakeSource::vtkLayerCakeSource()
  : Model(new Internals)
{
  // (An optional input: the section's strokes, as vtkSectionStrokeSource
  // makes them; without one, FileName or DocumentText.)
  this->SetNumberOfInputPorts(1);
}

int vtkLayerCakeSource::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

vtkLayerCakeSource::~vtkLayerCakeSource()
{
  this->SetFileName(nullptr);
}

void vtkLayerCakeSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "DocumentText: " << (this->DocumentText.empty() ? "(none)" : "(set)") << "\n";
  os << indent << "EdgeLength: " << this->EdgeLength << "\n";
  os << indent << "TileSize: " << this->TileSize << "\n";
  os << indent << "ArcLengthPins: " << this->ArcLengthPins << "\n";
  os << indent << "Depth: " << this->Depth << "\n";
}

namespace
{
vtkSmartPointer<vtkPolyData> blockPolyData(const geosketch::LayerBlockSolid& solid, double tile)
{
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(solid.points.size()));
  vtkNew<vtkFloatArray> tcoords, normals;
  vtkNew<vtkDoubleArray> elevation;
  tcoords->SetName("TCoords");
  tcoords->SetNumberOfComponents(2);
  tcoords->SetNumberOfTuples(points->GetNumberOfPoints());
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(points->GetNumberOfPoints());
  normals->Fill(0.0);
  elevation->SetName("Elevation");
  elevation->SetNumberOfTuples(points->GetNumberOfPoints());
  for (std::size_t i = 0; i < solid.points.size(); ++i)
  {
    const auto& p = solid.points[i];
    points->SetPoint(static_cast<vtkIdType>(i), p.x(), p.y(), p.z());
    tcoords->SetTuple2(static_cast<vtkIdType>(i), solid.uv[i].x() / tile, solid.uv[i].y() / tile);
    elevation->SetValue(static_cast<vtkIdType>(i), p.y());
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(static_cast<vtkIdType>(solid.triangles.size()), 3 * static_cast<vtkIdType>(solid.triangles.size()));
  vtkNew<vtkIntArray> face;
  face->SetName("Face");
  face->SetNumberOfTuples(static_cast<vtkIdType>(solid.triangles.size()));
  for (std::size_t t = 0; t < solid.triangles.size(); ++t)
  {
    const auto& tri = solid.triangles[t];
    const vtkIdType ids[3] = { tri[0], tri[1], tri[2] };
    polys->InsertNextCell(3, ids);
    face->SetValue(static_cast<vtkIdType>(t), static_cast<int>(solid.faces[t]));
    // Points are shared within a plane only: the triangle's normal is the point's.
    const Eigen::Vector3d n =
      (solid.points[tri[1]] - solid.points[tri[0]]).cross(solid.points[tri[2]] - solid.points[tri[0]]).normalized();
    for (int v : tri)
      normals->SetTuple3(v, n.x(), n.y(), n.z());
  }
  poly->SetPoints(points);
  poly->SetPolys(polys);
  poly->GetPointData()->SetTCoords(tcoords);
  poly->GetPointData()->SetNormals(normals);
  poly->GetPointData()->AddArray(elevation);
  poly->GetCellData()->AddArray(face);
  return poly;
}

template <typename Array, typename T>
void addField(vtkDataObject* object, const char* name, std::initializer_list<T> values)
{
  vtkNew<Array> a;
  a->SetName(name);
  a->SetNumberOfComponents(static_cast<int>(values.size()));
  a->SetNumberOfTuples(1);
  int k = 0;
  for (T v : values)
    a->SetComponent(0, k++, v);
  object->GetFieldData()->AddArray(a);
}
}

int vtkLayerCakeSource::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outputVector, 0);
  this->LastError.clear();
  this->Model->built = false;
  const std::string name = this->FileName ? this->FileName : "section";
  geosketch::SectionDocument document;
  vtkPolyData* strokes = this->GetNumberOfInputConnections(0) ? vtkPolyData::GetData(inputVector[0], 0) : nullptr;
  try
  {
    if (strokes)
      document = geosketch::sectionDocumentFromPolyData(strokes, name == "section" ? "section strokes" : name);
    else if (!this->DocumentText.empty())
      document = geosketch::parseSectionDocument(this->DocumentText, name);
    else if (this->FileName && *this->FileName)
      document = geosketch::readSectionDocument(this->FileName);
    else
      throw std::runtime_error("no FileName or DocumentText");
  }
  catch (const std::exception& e)
  {
    this->LastError = e.what();
    vtkErrorMacro(<< this->LastError);
    return 0;
  }

  if (this->Depth > 0.0)
    document.section.depth = this->Depth;

  Internals& m = *this->Model;
  geosketch::SectionMesh mesh;
  geosketch::SectionTexture texture;
  std::vector<geosketch::LayerBlockSolid> solids;
  const auto& frame = document.section;
  try
  {
    m.model = geosketch::buildLayerCake(document);
    this->UpdateProgress(0.1);
    geosketch::SectionMeshOptions meshing;
    meshing.edgeLength = this->EdgeLength;
    mesh = geosketch::refineOneToFour(geosketch::meshSection(m.model, meshing));
    this->UpdateProgress(0.5);
    geosketch::SectionTextureOptions texturing;
    texturing.arcLengthPins = this->ArcLengthPins;
    texture = geosketch::textureSection(m.model, mesh, texturing, geosketch::smpFor);
    this->UpdateProgress(0.8);
    solids = geosketch::extrudeBlocks(mesh, texture, frame.depth, frame.height);
  }
  catch (const std::exception& e)
  {
    // (The kernel rejects bad strokes without throwing; this is a failure of its own.)
    this->LastError = name + ": the section could not be built: " + e.what();
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  m.blocksPerLayer = mesh.blocksPerLayer;

  // The map's quality over the layers the boundaries texture.
  std::vector<char> guided(m.model.layerCount(), 0);
  for (const auto& t : m.model.textures)
    guided[t.layer] = 1;
  std::vector<std::array<int, 3>> triangles;
  std::vector<std::array<geosketch::Point2, 3>> uv;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    if (!guided[mesh.layer[t]])
    {
      triangles.push_back(mesh.triangles[t]);
      uv.push_back(texture.uv[t]);
    }
  m.distortion = geosketch::angleDistortion(mesh.points, triangles, uv);

  const double tile = this->TileSize > 0 ? this->TileSize : std::min(frame.width, frame.height) / 4.0;
  vtkNew<vtkMultiBlockDataSet> layers;
  layers->SetNumberOfBlocks(static_cast<unsigned int>(solids.size()));
  for (std::size_t b = 0; b < solids.size(); ++b)
  {
    const geosketch::LayerBlockSolid& s = solids[b];
    vtkSmartPointer<vtkPolyData> poly = blockPolyData(s, tile);
    const geosketch::SectionLayer* layer =
      s.layer < static_cast<int>(document.layers.size()) ? &document.layers[s.layer] : nullptr;
    const std::string* pattern = layer && layer->pattern ? &*layer->pattern : nullptr;
    std::array<double, 3> color = geosketch::defaultLayerColor(pattern, s.layer);
    if (layer && layer->color)
      if (const auto rgb = geosketch::parseHexColor(*layer->color))
        color = *rgb;
    addField<vtkIntArray, int>(poly, "Layer", { s.layer });
    addField<vtkIntArray, int>(poly, "Block", { s.index });
    addField<vtkIntArray, int>(poly, "Blocks", { s.blocks });
    addField<vtkDoubleArray, double>(poly, "Color", { color[0], color[1], color[2] });
    addField<vtkDoubleArray, double>(poly, "Opacity", { layer ? layer->opacity : 1.0 });
    vtkNew<vtkStringArray> patternName;
    patternName->SetName("Pattern");
    patternName->InsertNextValue(pattern ? *pattern : "");
    poly->GetFieldData()->AddArray(patternName);
    layers->SetBlock(static_cast<unsigned int>(b), poly);
    std::string blockName = "layer" + std::to_string(s.layer);
    if (s.blocks > 1)
      blockName += "-" + std::to_string(s.index);
    layers->GetMetaData(static_cast<unsigned int>(b))->Set(vtkCompositeDataSet::NAME(), blockName.c_str());
  }

  const std::vector<geosketch::DrawnLine> lines = geosketch::projectDrawings(m.model);
  vtkNew<vtkMultiBlockDataSet> drawings;
  drawings->SetNumberOfBlocks(static_cast<unsigned int>(lines.size()));
  for (std::size_t k = 0; k < lines.size(); ++k)
  {
    vtkNew<vtkPolyData> poly;
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    vtkNew<vtkCellArray> cells;
    cells->InsertNextCell(static_cast<vtkIdType>(lines[k].points.size()));
    for (const auto& p : lines[k].points)
      cells->InsertCellPoint(points->InsertNextPoint(p.x(), p.y(), p.z()));
    poly->SetPoints(points);
    poly->SetLines(cells);
    addField<vtkDoubleArray, double>(poly, "Color", { lines[k].color[0], lines[k].color[1], lines[k].color[2] });
    addField<vtkDoubleArray, double>(poly, "Width", { lines[k].width });
    addField<vtkIntArray, int>(poly, "Stroke", { lines[k].stroke });
    drawings->SetBlock(static_cast<unsigned int>(k), poly);
    drawings->GetMetaData(static_cast<unsigned int>(k))
      ->Set(vtkCompositeDataSet::NAME(), ("drawing" + std::to_string(k)).c_str());
  }
  // The fault traces on the copy's face (z = depth), lifted off it as the drawings are.
  const double lift = 1e-3 * std::sqrt(frame.width * frame.width + frame.height * frame.height + frame.depth * frame.depth);
  vtkNew<vtkPolyData> traces;
  {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    vtkNew<vtkCellArray> cells;
    vtkNew<vtkIntArray> stroke;
    stroke->SetName("Stroke");
    const geosketch::Box2 box{ 0, 0, frame.width, frame.height };
    for (const geosketch::LayerCakeFault& f : m.model.faults)
      for (const geosketch::Polyline2& piece : f.pieces)
      {
        vtkIdType open = -1;
        for (std::size_t i = 1; i < piece.size(); ++i)
        {
          double t0 = 0, t1 = 1;
          if (!geosketch::clipSegment(box, piece[i - 1], piece[i], t0, t1) || t1 <= t0)
          {
            open = -1;
            continue;
          }
          const geosketch::Point2 a = piece[i - 1] + t0 * (piece[i] - piece[i - 1]);
          const geosketch::Point2 b = piece[i - 1] + t1 * (piece[i] - piece[i - 1]);
          const vtkIdType ia = points->InsertNextPoint(a.x(), a.y(), frame.depth + lift);
          const vtkIdType ib = points->InsertNextPoint(b.x(), b.y(), frame.depth + lift);
          const vtkIdType ids[2] = { ia, ib };
          cells->InsertNextCell(2, ids);
          stroke->InsertNextValue(f.stroke);
          open = ib;
        }
        (void)open;
      }
    traces->SetPoints(points);
    traces->SetLines(cells);
    traces->GetCellData()->AddArray(stroke);
  }
  output->SetNumberOfBlocks(3);
  output->SetBlock(2, m.model.faults.empty() ? nullptr : traces.GetPointer());
  output->GetMetaData(2u)->Set(vtkCompositeDataSet::NAME(), "faults");
  output->SetBlock(0, layers);
  output->GetMetaData(0u)->Set(vtkCompositeDataSet::NAME(), "layers");
  // (VTK's XML writer fails on an empty multiblock: no drawings, no block.)
  output->SetBlock(1, lines.empty() ? nullptr : drawings.GetPointer());
  output->GetMetaData(1u)->Set(vtkCompositeDataSet::NAME(), "drawings");
  m.built = true;
  this->UpdateProgress(1.0);
  return 1;
}

int vtkLayerCakeSource::GetNumberOfStrokes()
{
  return static_cast<int>(this->Model->model.strokes.size());
}

std::string vtkLayerCakeSource::GetStrokeOperation(int stroke)
{
  if (stroke < 0 || stroke >= this->GetNumberOfStrokes())
    return "";
  return geosketch::sectionOpName(this->Model->model.strokes[stroke].op);
}

bool vtkLayerCakeSource::GetStrokeAccepted(int stroke)
{
  return stroke >= 0 && stroke < this->GetNumberOfStrokes() && this->Model->model.strokes[stroke].accepted;
}

std::string vtkLayerCakeSource::GetStrokeRule(int stroke)
{
  if (stroke < 0 || stroke >= this->GetNumberOfStrokes())
    return "";
  return this->Model->model.strokes[stroke].rule;
}

std::string vtkLayerCakeSource::GetStrokeMessage(int stroke)
{
  if (stroke < 0 || stroke >= this->GetNumberOfStrokes())
    return "";
  return this->Model->model.strokes[stroke].message;
}

int vtkLayerCakeSource::GetNumberOfLayers()
{
  return this->Model->built ? this->Model->model.layerCount() : 0;
}

int vtkLayerCakeSource::GetNumberOfBlocks(int layer)
{
  const auto& b = this->Model->blocksPerLayer;
  return layer >= 0 && layer < static_cast<int>(b.size()) ? b[layer] : 0;
}

int vtkLayerCakeSource::LayerAt(double x, double y)
{
  if (!this->Model->built)
    return -1;
  return geosketch::layerAt(this->Model->model, geosketch::Point2(x, y));
}

double vtkLayerCakeSource::GetMeanAngleDistortion()
{
  return this->Model->distortion.mean;
}

int vtkLayerCakeSource::GetFlippedTriangles()
{
  return this->Model->distortion.flipped;
}
