// The rock solids' .vtp files, written from the kernel's mesh: the bytes
// vtkXMLPolyDataWriter writes for the block rockSolidBlock makes, and read
// back by VTK's reader as that block.
#include "GeologicModel.h"
#include "MapDocumentIO.h"
#include "MapInterpretation.h"
#include "ModelLegend.h"
#include "RockSolidBlocks.h"
#include "RockSolidVtpFile.h"
#include "RockSolids.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

using namespace geosketch;

namespace
{
std::string bytesOf(const std::filesystem::path& file)
{
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// What the .vtm writer wrote before: the block, by VTK's writer.
void writeWithVtk(const RockSolid& solid, const LegendRock& rock, const std::filesystem::path& file)
{
  const vtkSmartPointer<vtkPolyData> block = rockSolidBlock(solid, rock);
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(block);
  writer->SetFileName(file.string().c_str());
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetCompressorTypeToLZ4();
  ASSERT_EQ(writer->Write(), 1);
}

struct Solids
{
  std::vector<RockSolid> solids;
  std::vector<LegendRock> legend;
};

Solids domeSolids(int n)
{
  const MapDocument doc = readMapDocument(std::string(GEOSKETCH_DATA_DIR) + "/maps/fig09-dome.json");
  const MapInterpretation interpretation = interpretMap(doc);
  const GeologicModel model = GeologicModel::build(doc, interpretation);
  RockSolidsOptions options;
  options.nx = options.ny = n;
  options.nz = n / 2;
  Solids s;
  s.solids = rockSolids(model, options);
  s.legend = modelLegend(doc, interpretation, model);
  return s;
}

std::filesystem::path scratch(const std::string& name)
{
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "geosketch-vtp-test";
  std::filesystem::create_directories(folder);
  return folder / name;
}
}

TEST(RockSolidVtpFile, TheBytesVtkWritesForTheBlock)
{
  // Fig. 9's dome at 40 x 40 x 20: rocks of thousands of triangles, so that
  // every large array (the names, the points, the triangles) spans several
  // 32 KB blocks, and the names' blocks cut a name in two.
  const Solids s = domeSolids(40);
  ASSERT_GE(s.solids.size(), 3u);
  std::size_t largest = 0;
  for (const RockSolid& solid : s.solids)
    largest = std::max(largest, solid.mesh.triangles.size());
  ASSERT_GT(largest * 30, 3 * 32768u) << "no rock's names span three blocks";
  int k = 0;
  for (const RockSolid& solid : s.solids)
  {
    // The legend's rock, and again with a long name (a heap string in a
    // vtkStringArray, cut by the blocks at another place), a pattern or
    // none, and another colour and series.
    LegendRock rock = s.legend.at(static_cast<std::size_t>(solid.rock));
    std::vector<LegendRock> variants = { rock };
    rock.name = "Mount McRae Shale & <Mount Sylvia> \"Formation\" " + std::to_string(k);
    rock.pattern = k % 2 ? "" : "sandstone";
    rock.color = { { 0.1 * k, 1.0, 0.333 } };
    rock.series = 7 + k;
    rock.ageRank = 12 - k;
    variants.push_back(rock);
    for (const LegendRock& variant : variants)
    {
      const auto vtk = scratch("vtk.vtp"), ours = scratch("ours.vtp");
      writeWithVtk(solid, variant, vtk);
      ASSERT_TRUE(cli::writeRockSolidVtp(solid, variant, ours));
      const std::string expected = bytesOf(vtk), written = bytesOf(ours);
      ASSERT_GT(expected.size(), 1000u);
      EXPECT_EQ(written.size(), expected.size()) << variant.name;
      if (written != expected)
      {
        std::size_t at = 0;
        while (at < written.size() && at < expected.size() && written[at] == expected[at])
          ++at;
        ADD_FAILURE() << variant.name << ": the files part at byte " << at << ": VTK's\n"
                      << expected.substr(at > 200 ? at - 200 : 0, 400) << "\nours\n"
                      << written.substr(at > 200 ? at - 200 : 0, 400);
      }
    }
    ++k;
  }
}

TEST(RockSolidVtpFile, ReadBackAsTheBlock)
{
  const Solids s = domeSolids(24);
  ASSERT_FALSE(s.solids.empty());
  const RockSolid& solid = s.solids.front();
  LegendRock rock = s.legend.at(static_cast<std::size_t>(solid.rock));
  rock.name = "Boolgeeda_Iron_Formation";
  const auto file = scratch("read.vtp");
  ASSERT_TRUE(cli::writeRockSolidVtp(solid, rock, file));
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(file.string().c_str());
  reader->Update();
  vtkPolyData* read = reader->GetOutput();
  ASSERT_EQ(read->GetNumberOfPoints(), static_cast<vtkIdType>(solid.mesh.points.size()));
  ASSERT_EQ(read->GetNumberOfPolys(), static_cast<vtkIdType>(solid.mesh.triangles.size()));
  for (std::size_t p = 0; p < solid.mesh.points.size(); p += 97)
  {
    double x[3];
    read->GetPoint(static_cast<vtkIdType>(p), x);
    EXPECT_EQ(Point3(x[0], x[1], x[2]), solid.mesh.points[p]);
  }
  vtkNew<vtkIdList> ids;
  for (std::size_t t = 0; t < solid.mesh.triangles.size(); t += 89)
  {
    read->GetCellPoints(static_cast<vtkIdType>(t), ids);
    ASSERT_EQ(ids->GetNumberOfIds(), 3);
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(ids->GetId(c), solid.mesh.triangles[t][static_cast<std::size_t>(c)]);
  }
  auto* names = vtkStringArray::SafeDownCast(read->GetCellData()->GetAbstractArray("rock"));
  ASSERT_NE(names, nullptr);
  ASSERT_EQ(names->GetNumberOfValues(), read->GetNumberOfCells());
  for (vtkIdType c = 0; c < names->GetNumberOfValues(); ++c)
    ASSERT_EQ(names->GetValue(c), rock.name) << "cell " << c;
  vtkDataArray* series = read->GetCellData()->GetArray("series");
  ASSERT_NE(series, nullptr);
  EXPECT_EQ(series->GetRange()[0], rock.series);
  EXPECT_EQ(series->GetRange()[1], rock.series);
  vtkDataArray* volume = read->GetFieldData()->GetArray("Volume");
  ASSERT_NE(volume, nullptr);
  EXPECT_EQ(volume->GetTuple1(0), solid.volume);
}

TEST(RockSolidVtpFile, LeavesToVtkWhatItCannotWriteAndSaysWhereItCannot)
{
  RockSolid empty;
  LegendRock rock;
  rock.name = "A";
  EXPECT_FALSE(cli::writeRockSolidVtp(empty, rock, scratch("empty.vtp")));
  EXPECT_FALSE(std::filesystem::exists(scratch("empty.vtp")));
  const Solids s = domeSolids(12);
  ASSERT_FALSE(s.solids.empty());
  try
  {
    cli::writeRockSolidVtp(s.solids.front(), s.legend.at(static_cast<std::size_t>(s.solids.front().rock)),
      scratch("no-such-folder") / "x.vtp");
    FAIL() << "no error for a file in a folder that does not exist";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("no-such-folder"), std::string::npos) << e.what();
  }
}
