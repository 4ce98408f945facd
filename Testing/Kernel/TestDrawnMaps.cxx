// The bundled maps drawn by hand (Data/maps/drawn: each typed structure of
// Data/maps as its symbol strokes, with its dip written in handwritten
// digits) read as the typed maps do: every symbol recognized and every dip
// read, the same structures (dip directions within a degree), the same
// series and age order, and the same rock solids: volumes within a
// thousandth of the box, or a hundredth where the map has a fault (the
// fault's surface is fitted segment by segment to its trace, and a drawn
// trace, simplified, keeps other vertices than the typed polyline's three;
// the hand moves a rock's volume by up to half a percent of the box there).
// A drawn fault takes the default throw, so it is compared with its typed
// structure at the default throw.
#include "GeologicModel.h"
#include "MapDocumentIO.h"
#include "MapInterpretation.h"
#include "RockSolids.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

using namespace geosketch;

namespace
{
std::map<std::string, double> volumes(const MapDocument& doc, const MapInterpretation& in)
{
  const GeologicModel model = GeologicModel::build(doc, in);
  RockSolidsOptions options;
  options.nx = options.ny = 30;
  options.nz = 11;
  std::map<std::string, double> out;
  for (const RockSolid& s : rockSolids(model, options))
    out[model.rockNames()[static_cast<std::size_t>(s.rock)]] += s.volume;
  return out;
}
}

TEST(DrawnMaps, ReadAsTheirTypedMaps)
{
  const std::filesystem::path drawnDir = std::filesystem::path(GEOSKETCH_DATA_DIR) / "maps" / "drawn";
  int maps = 0;
  for (const auto& entry : std::filesystem::directory_iterator(drawnDir))
  {
    if (entry.path().extension() != ".json")
      continue;
    ++maps;
    const std::string name = entry.path().stem().string();
    SCOPED_TRACE(name);
    MapDocument typed = readMapDocument((drawnDir.parent_path() / (name + ".json")).string());
    for (Structure& st : typed.structures)
      st.throwValue.reset(); // (a symbol gives no throw: the default)
    const MapDocument drawn = readMapDocument(entry.path().string());
    EXPECT_TRUE(drawn.structures.empty());
    const MapInterpretation a = interpretMap(typed), b = interpretMap(drawn);
    EXPECT_TRUE(b.unrecognized.empty());
    for (const std::string& w : b.warnings)
      EXPECT_EQ(w.find("symbol strokes"), std::string::npos) << w;
    ASSERT_EQ(b.structures.size(), typed.structures.size());
    for (std::size_t k = 0; k < typed.structures.size(); ++k)
    {
      const Structure &t = typed.structures[k], &d = b.structures[k];
      EXPECT_EQ(d.type, t.type) << "structure " << k;
      EXPECT_EQ(d.dip, t.dip) << "structure " << k;
      EXPECT_EQ(d.hangingWall, t.hangingWall) << "structure " << k;
      if (t.type == StructureType::DipStrike)
      {
        EXPECT_LE(std::abs(std::remainder(d.dipDirection - t.dipDirection, 360.0)), 1.0) << "structure " << k;
        EXPECT_LE((d.at - t.at).norm(), 0.005 * typed.map.bounds.diagonal()) << "structure " << k;
      }
    }
    ASSERT_EQ(a.series.size(), b.series.size());
    for (std::size_t s = 0; s < a.series.size(); ++s)
    {
      EXPECT_EQ(a.series[s].rocks, b.series[s].rocks);
      EXPECT_EQ(a.series[s].ordered, b.series[s].ordered);
    }
    const auto va = volumes(typed, a), vb = volumes(drawn, b);
    const Box2& box = typed.map.bounds;
    const double boxVolume = (box.xmax - box.xmin) * (box.ymax - box.ymin) * (typed.map.top - typed.map.bottom);
    bool faulted = false;
    for (const Structure& st : typed.structures)
      faulted = faulted || isFault(st.type);
    const double tolerance = (faulted ? 1e-2 : 1e-3) * boxVolume;
    ASSERT_EQ(va.size(), vb.size());
    for (const auto& [rock, v] : va)
    {
      ASSERT_TRUE(vb.count(rock)) << rock;
      EXPECT_LE(std::abs(vb.at(rock) - v), tolerance) << rock;
    }
  }
  EXPECT_GE(maps, 11);
}
