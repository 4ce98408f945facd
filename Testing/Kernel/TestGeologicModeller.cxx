// GeologicModeller: a model built again solves only the faults and series
// whose inputs changed, keeps the others with their ids, and is the model
// GeologicModel::build makes of the same document.
#include "GeologicModeller.h"
#include "SessionProbes.h"

#include <gtest/gtest.h>

#include <set>

using namespace geosketch;
using namespace geosketch::testing;

TEST(GeologicModeller, TheSameDocumentAgainSolvesNothing)
{
  for (const std::string& name : bundledMaps())
  {
    const MapDocument doc = bundledMap(name);
    const MapInterpretation in = interpretMap(doc);
    GeologicModeller modeller;
    const GeologicModel first = modeller.build(doc, in);
    const GeologicModel second = modeller.build(doc, in);
    EXPECT_EQ(modeller.lastBuild().seriesSolved, 0u) << name;
    EXPECT_EQ(modeller.lastBuild().faultsSolved, 0u) << name;
    EXPECT_EQ(modeller.lastBuild().seriesKept, in.series.size()) << name;
    for (std::size_t s = 0; s < first.numberOfSeries(); ++s)
      EXPECT_EQ(first.seriesFunctionId(static_cast<int>(s)), second.seriesFunctionId(static_cast<int>(s))) << name;
    for (std::size_t f = 0; f < first.faults().size(); ++f)
      EXPECT_EQ(first.faultFunctionId(static_cast<int>(f)), second.faultFunctionId(static_cast<int>(f))) << name;
    EXPECT_TRUE(sameModel(second, GeologicModel::build(doc, in))) << name;
  }
}

TEST(GeologicModeller, AContactOfTheYoungerSeriesKeepsTheOlderSeriesFunction)
{
  // Fig. 14: the last contact (Chalk) lies in the younger series, above
  // the unconformity: the older series keeps its function.
  const MapDocument doc = bundledMap("fig14-complex");
  MapDocument before = doc;
  before.strokes.erase(before.strokes.begin() + 9); // the Chalk contact
  GeologicModeller modeller;
  const MapInterpretation inBefore = interpretMap(before);
  const GeologicModel a = modeller.build(before, inBefore);
  const MapInterpretation in = interpretMap(doc);
  const GeologicModel b = modeller.build(doc, in);
  EXPECT_EQ(modeller.lastBuild().faultsSolved, 0u);
  EXPECT_EQ(modeller.lastBuild().seriesSolved, 1u);
  EXPECT_EQ(modeller.lastBuild().seriesKept, 1u);
  std::set<std::uint64_t> idsBefore;
  for (std::size_t s = 0; s < a.numberOfSeries(); ++s)
    idsBefore.insert(a.seriesFunctionId(static_cast<int>(s)));
  int kept = 0;
  for (std::size_t s = 0; s < b.numberOfSeries(); ++s)
    kept += idsBefore.count(b.seriesFunctionId(static_cast<int>(s))) > 0;
  EXPECT_EQ(kept, 1);
  EXPECT_TRUE(sameModel(b, GeologicModel::build(doc, in)));
}

TEST(GeologicModeller, AFaultChangedIsSolvedWithWhatItDisplaces)
{
  // Fig. 14's reverse fault (structure 6) and normal fault (7, the
  // youngest): the older fault's throw changed, the younger is kept, and
  // every series the older displaces is solved again.
  const MapDocument doc = bundledMap("fig14-complex");
  const MapInterpretation in = interpretMap(doc);
  GeologicModeller modeller;
  GeologicModelReport report;
  modeller.build(doc, in, &report);
  MapDocument changed = doc;
  changed.structures[6].throwValue = 2 * faultThrow(doc, 6);
  GeologicModelReport changedReport;
  const GeologicModel b = modeller.build(changed, in, &changedReport);
  EXPECT_EQ(modeller.lastBuild().faultsSolved, 1u);
  EXPECT_EQ(modeller.lastBuild().faultsKept, 1u);
  std::size_t displaced = 0;
  for (const auto& s : changedReport.series)
    for (int f : s.faults)
      displaced += f == 6;
  EXPECT_EQ(modeller.lastBuild().seriesSolved, displaced);
  EXPECT_TRUE(sameModel(b, GeologicModel::build(changed, in)));
  // And back: the first solutions are still kept.
  modeller.build(doc, in);
  EXPECT_EQ(modeller.lastBuild().faultsSolved, 0u);
  EXPECT_EQ(modeller.lastBuild().seriesSolved, 0u);
}

TEST(GeologicModeller, ALegendThicknessIsAnInputOfItsSeries)
{
  const MapDocument doc = bundledMap("fig10-normal-fault");
  const MapInterpretation in = interpretMap(doc);
  GeologicModeller modeller;
  modeller.build(doc, in);
  MapDocument thick = doc;
  for (RockLegend& rock : thick.rocks)
    if (rock.name == "Shale")
      rock.thickness = 75.0;
  const GeologicModel b = modeller.build(thick, in);
  EXPECT_EQ(modeller.lastBuild().seriesSolved, 1u);
  EXPECT_TRUE(sameModel(b, GeologicModel::build(thick, in)));
}
