// Constraints read from a map: contact samples on the base of the younger
// rock at the map surface, bedding normals from dip-strikes, limbs of folds,
// radial limbs of domes, and field data marked as present-day positions.
#include "MapConstraints.h"
#include "MapDocumentIO.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace geosketch;

namespace
{
MapDocument parse(const std::string& text)
{
  return parseMapDocument(text, "test.json");
}

const std::string Head = R"({"format": "geosketch-map/1",
  "map": {"bounds": [0, 0, 1000, 1000], "top": 0, "bottom": -400, "base_rock": "A"},
  "strokes": [{"pen": "contact", "rock": "B", "side": "right", "points": [[500, -50], [500, 1050]]}],)";
}

TEST(MapConstraints, BeddingNormal)
{
  const Eigen::Vector3d n = beddingNormal(30, 90);
  EXPECT_NEAR(n.x(), 0.5, 1e-12);
  EXPECT_NEAR(n.y(), 0.0, 1e-12);
  EXPECT_NEAR(n.z(), std::sqrt(3.0) / 2, 1e-12);
  EXPECT_NEAR(beddingNormal(120, 0).z(), -0.5, 1e-12); // overturned
}

TEST(MapConstraints, ContactsAndDipStrike)
{
  const MapDocument doc = parse(Head + R"("structures": [{"type": "dip-strike", "at": [300, 500], "dip": 30, "dip_direction": 90}]})");
  const MapInterpretation in = interpretMap(doc);
  const auto c = mapConstraints(doc, in);
  ASSERT_EQ(c.size(), 1u);
  ASSERT_GT(c[0].points.size(), 50u); // every 1% of the diagonal along 1000
  for (const auto& p : c[0].points)
  {
    EXPECT_NEAR(p.position.x(), 500, 1e-6);
    EXPECT_EQ(p.position.z(), 0.0);
    EXPECT_EQ(p.surface, 1); // the base of B
    EXPECT_FALSE(p.observed);
  }
  ASSERT_EQ(c[0].gradients.size(), 1u);
  EXPECT_NEAR((c[0].gradients[0].gradient - beddingNormal(30, 90)).norm(), 0, 1e-12);
  EXPECT_EQ(c[0].gradientSources[0], "structure 0");
}

TEST(MapConstraints, FoldLimbsAndDomeRadii)
{
  {
    const MapDocument doc = parse(Head + R"("structures": [{"type": "dip-strike", "at": [300, 500], "dip": 30, "dip_direction": 90},
      {"type": "anticline", "trace": [[200, 0], [200, 1000]], "limb_dip": 40}]})");
    const auto c = mapConstraints(doc, interpretMap(doc));
    int limbs = 0;
    for (std::size_t k = 0; k < c[0].gradients.size(); ++k)
      if (c[0].gradientSources[k] == "structure 1")
      {
        ++limbs;
        const auto& g = c[0].gradients[k];
        // Dipping away from the trace at 40 degrees.
        EXPECT_NEAR(std::acos(g.gradient.z()) * 180 / M_PI, 40, 1e-9);
        EXPECT_GT(g.gradient.x() * (g.position.x() - 200), 0);
      }
    EXPECT_GE(limbs, 8);
  }
  {
    const MapDocument doc = parse(Head + R"("structures": [{"type": "basin", "at": [250, 500], "limb_dip": 20}]})");
    const auto c = mapConstraints(doc, interpretMap(doc));
    ASSERT_EQ(c[0].gradients.size(), 9u); // the centre and 8 limbs
    EXPECT_NEAR(c[0].gradients[0].gradient.z(), 1.0, 1e-12);
    for (std::size_t k = 1; k < 9; ++k)
    {
      const auto& g = c[0].gradients[k];
      const Point2 out(g.position.x() - 250, g.position.y() - 500);
      EXPECT_LT(g.gradient.x() * out.x() + g.gradient.y() * out.y(), 0); // dips toward the centre
      EXPECT_LE(out.norm(), 0.05 * std::sqrt(2.0) * 1000 + 1e-9);
    }
  }
}

TEST(MapConstraints, ObservationsAreMarkedAndCheckedByName)
{
  const MapDocument doc = parse(Head + R"("structures": [{"type": "dip-strike", "at": [300, 500], "dip": 30, "dip_direction": 90}],
    "observations": {"contacts": [[700, 500, -100, "B"], [700, 500, -100, "Z"], [700, 500, 50, "B"], [100, 100, -10, "A"]],
      "orientations": [[700, 500, -100, 30, 90, "B"]]}})");
  std::vector<std::string> warnings;
  const auto c = mapConstraints(doc, interpretMap(doc), &warnings);
  int observed = 0;
  for (const auto& p : c[0].points)
    observed += p.observed;
  EXPECT_EQ(observed, 1);
  EXPECT_TRUE(c[0].gradientObserved.back());
  ASSERT_EQ(warnings.size(), 3u);
  EXPECT_NE(warnings[0].find("/observations/contacts/1"), std::string::npos);
  EXPECT_NE(warnings[0].find("\"Z\""), std::string::npos);
  EXPECT_NE(warnings[1].find("oldest rock"), std::string::npos); // A has no base
  EXPECT_NE(warnings[2].find("1 contact observation(s) lies outside the model box"), std::string::npos);
  EXPECT_NE(warnings[2].find("/observations/contacts/2"), std::string::npos); // above the top
}
