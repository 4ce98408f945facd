// The document readers and writers of Modules/Core/Kernel: geosketch-map/1
// (map-sketch.md) and geosketch-section/1 (section-sketch.md).
#include "DocumentError.h"
#include "JsonFields.h"
#include "MapDocumentIO.h"
#include "SectionDocument.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <ostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace geosketch
{
namespace
{
namespace fs = std::filesystem;

constexpr const char* BrokenName = "sketches/broken-map.json";

// A valid map document head; members are appended after the "map" member.
const std::string MapHead =
  R"({"format": "geosketch-map/1", "map": {"bounds": [0, 0, 100, 100], "bottom": -50})";

std::string mapWith(const std::string& members)
{
  return MapHead + ", " + members + "}";
}

std::string mapFrame(const std::string& map)
{
  return R"({"format": "geosketch-map/1", "map": )" + map + "}";
}

std::string withStrokes(const std::string& strokes)
{
  return mapWith(R"("strokes": [)" + strokes + "]");
}

std::string withStructures(const std::string& structures)
{
  return mapWith(R"("structures": [)" + structures + "]");
}

std::string withRocks(const std::string& rocks)
{
  return mapWith(R"("rocks": [)" + rocks + "]");
}

std::string withColumn(const std::string& column)
{
  return mapWith(R"("column": [)" + column + "]");
}

std::string withObservations(const std::string& observations)
{
  return mapWith(R"("observations": )" + observations);
}

std::string nested(int levels, const std::string& inner)
{
  return std::string(levels, '[') + inner + std::string(levels, ']');
}

const std::string GoodStroke = R"({"pen": "contact", "points": [[0, 0], [10, 10]]})";

struct MalformedCase
{
  std::string name; // a gtest parameter name: letters, digits, '_'
  std::string text;
  std::string pointer;
  std::vector<std::string> messageParts = {};
};

// How gtest shows a case (instead of its bytes).
void PrintTo(const MalformedCase& c, std::ostream* os)
{
  *os << c.name << " (expected pointer \"" << c.pointer << "\")";
}

std::string caseName(const testing::TestParamInfo<MalformedCase>& info)
{
  return info.param.name;
}

void expectDocumentError(const std::exception_ptr& thrown, const MalformedCase& c,
  const std::string& file)
{
  try
  {
    std::rethrow_exception(thrown);
  }
  catch (const DocumentError& e)
  {
    EXPECT_EQ(e.pointer(), c.pointer) << "message: " << e.message();
    EXPECT_FALSE(e.message().empty());
    EXPECT_EQ(e.file(), file);
    const std::string what = e.what();
    EXPECT_NE(what.find(file), std::string::npos) << what;
    if (!c.pointer.empty())
      EXPECT_NE(what.find(c.pointer), std::string::npos) << what;
    for (const auto& part : c.messageParts)
      EXPECT_NE(e.message().find(part), std::string::npos)
        << "expected \"" << part << "\" in: " << e.message();
  }
  catch (const std::exception& e)
  {
    ADD_FAILURE() << "expected a DocumentError, got another exception: " << e.what();
  }
  catch (...)
  {
    ADD_FAILURE() << "expected a DocumentError, got a non-standard exception";
  }
}

// ---------------------------------------------------------------------------
// (a) malformed map documents

std::vector<MalformedCase> malformedMapCases()
{
  return {
    // The document as a whole.
    { "not_json", "this is not json", "" },
    { "empty_input", "", "" },
    { "only_whitespace", "  \n\t ", "" },
    { "truncated", R"({"format": "geosketch-map/1", "map": {"bounds": [0, 0)", "" },
    { "top_level_array", R"([{"format": "geosketch-map/1"}])", "" },
    { "top_level_number", "42", "" },
    { "wrong_format", R"({"format": "geosketch-map/2", "map": {"bounds": [0, 0, 1, 1], "bottom": -1}})",
      "/format", { "geosketch-map/1" } },
    { "format_section", R"({"format": "geosketch-section/1", "map": {"bounds": [0, 0, 1, 1], "bottom": -1}})",
      "/format" },
    { "format_not_string", R"({"format": 1, "map": {"bounds": [0, 0, 1, 1], "bottom": -1}})", "/format" },
    { "missing_format", R"({"map": {"bounds": [0, 0, 1, 1], "bottom": -1}})", "", { "format" } },
    { "missing_map", R"({"format": "geosketch-map/1"})", "", { "map" } },
    { "map_not_object", R"({"format": "geosketch-map/1", "map": [0, 0, 1, 1]})", "/map" },
    // map
    { "missing_bounds", mapFrame(R"({"bottom": -1})"), "/map", { "bounds" } },
    { "bounds_not_array", mapFrame(R"({"bounds": {"xmin": 0}, "bottom": -1})"), "/map/bounds" },
    { "bounds_three_numbers", mapFrame(R"({"bounds": [0, 0, 1], "bottom": -1})"), "/map/bounds" },
    { "bounds_five_numbers", mapFrame(R"({"bounds": [0, 0, 1, 1, 1], "bottom": -1})"), "/map/bounds" },
    { "bounds_strings", mapFrame(R"({"bounds": ["0", "0", "1", "1"], "bottom": -1})"), "/map/bounds/0" },
    { "bounds_ymax_null", mapFrame(R"({"bounds": [0, 0, 1, null], "bottom": -1})"), "/map/bounds/3" },
    { "bounds_xmin_above_xmax", mapFrame(R"({"bounds": [100, 0, 0, 100], "bottom": -1})"), "/map/bounds" },
    { "bounds_ymin_above_ymax", mapFrame(R"({"bounds": [0, 100, 100, 0], "bottom": -1})"), "/map/bounds" },
    // Fuzz finding: a map 5e-324 wide cannot hold a contacts graph.
    { "bounds_too_narrow", mapFrame(R"({"bounds": [0, 0, 5e-324, 1], "bottom": -1})"), "/map/bounds" },
    { "bounds_narrow_for_their_magnitude", mapFrame(R"({"bounds": [1e8, 0, 100000000.00001, 1], "bottom": -1})"), "/map/bounds" },
    { "bounds_zero_width", mapFrame(R"({"bounds": [5, 0, 5, 100], "bottom": -1})"), "/map/bounds" },
    { "bottom_equals_top", mapFrame(R"({"bounds": [0, 0, 1, 1], "top": 10, "bottom": 10})"), "/map/bottom" },
    { "bottom_above_top", mapFrame(R"({"bounds": [0, 0, 1, 1], "top": 10, "bottom": 20})"), "/map/bottom" },
    { "bottom_above_default_top", mapFrame(R"({"bounds": [0, 0, 1, 1], "bottom": 5})"), "/map/bottom" },
    { "missing_bottom", mapFrame(R"({"bounds": [0, 0, 1, 1], "top": 0})"), "/map", { "bottom" } },
    { "top_string", mapFrame(R"({"bounds": [0, 0, 1, 1], "top": "0", "bottom": -1})"), "/map/top" },
    { "base_rock_empty", mapFrame(R"({"bounds": [0, 0, 1, 1], "bottom": -1, "base_rock": ""})"),
      "/map/base_rock" },
    // strokes
    { "strokes_not_array", mapWith(R"("strokes": {"pen": "contact"})"), "/strokes" },
    { "stroke_not_object", withStrokes(GoodStroke + ", 7"), "/strokes/1" },
    { "stroke_missing_pen", withStrokes(R"({"points": [[0, 0], [1, 1]]})"), "/strokes/0", { "pen" } },
    { "stroke_unknown_pen", withStrokes(R"({"pen": "pencil", "points": [[0, 0], [1, 1]]})"),
      "/strokes/0/pen", { "contact", "symbol", "base", "angle", "cut" } },
    { "stroke_missing_points", withStrokes(R"({"pen": "contact"})"), "/strokes/0", { "points" } },
    { "stroke_one_point", withStrokes(R"({"pen": "contact", "points": [[0, 0]]})"), "/strokes/0/points" },
    { "stroke_no_points", withStrokes(R"({"pen": "symbol", "points": []})"), "/strokes/0/points" },
    { "stroke_two_identical_points", withStrokes(R"({"pen": "contact", "points": [[3, 4], [3, 4]]})"),
      "/strokes/0/points" },
    { "stroke_point_three_coordinates",
      withStrokes(GoodStroke + R"(, {"pen": "base", "points": [[0, 0], [1, 1, 1], [2, 2]]})"),
      "/strokes/1/points/1" },
    { "stroke_point_one_coordinate", withStrokes(R"({"pen": "contact", "points": [[0, 0], [1]]})"),
      "/strokes/0/points/1" },
    { "stroke_point_not_array", withStrokes(R"({"pen": "contact", "points": [[0, 0], 5]})"),
      "/strokes/0/points/1" },
    { "stroke_point_coordinate_null", withStrokes(R"({"pen": "contact", "points": [[0, null], [1, 1]]})"),
      "/strokes/0/points/0/1" },
    { "stroke_point_coordinate_bool", withStrokes(R"({"pen": "contact", "points": [[0, 0], [true, 1]]})"),
      "/strokes/0/points/1/0" },
    { "time_count_mismatch",
      withStrokes(R"({"pen": "contact", "points": [[0, 0], [1, 1], [2, 2]], "time": [0, 1]})"),
      "/strokes/0/time" },
    { "time_not_array", withStrokes(R"({"pen": "contact", "points": [[0, 0], [1, 1]], "time": 3})"),
      "/strokes/0/time" },
    { "time_decreasing",
      withStrokes(R"({"pen": "contact", "points": [[0, 0], [1, 1], [2, 2]], "time": [0, 1, 0.5]})"),
      "/strokes/0/time/2" },
    { "time_string", withStrokes(R"({"pen": "contact", "points": [[0, 0], [1, 1]], "time": [0, "1"]})"),
      "/strokes/0/time/1" },
    { "zoom_zero", withStrokes(R"({"pen": "contact", "points": [[0, 0], [1, 1]], "zoom": 0})"),
      "/strokes/0/zoom" },
    { "zoom_negative", withStrokes(R"({"pen": "symbol", "points": [[0, 0], [1, 1]], "zoom": -0.5})"),
      "/strokes/0/zoom" },
    { "side_up", withStrokes(R"({"pen": "contact", "points": [[0, 0], [1, 1]], "side": "up"})"),
      "/strokes/0/side", { "left", "right" } },
    { "rock_empty", withStrokes(R"({"pen": "contact", "points": [[0, 0], [1, 1]], "rock": ""})"),
      "/strokes/0/rock" },
    { "rock_number", withStrokes(R"({"pen": "contact", "points": [[0, 0], [1, 1]], "rock": 5})"),
      "/strokes/0/rock" },
    { "group_fraction", withStrokes(R"({"pen": "symbol", "points": [[0, 0], [1, 1]], "group": 1.5})"),
      "/strokes/0/group" },
    { "group_string", withStrokes(R"({"pen": "symbol", "points": [[0, 0], [1, 1]], "group": "1"})"),
      "/strokes/0/group" },
    // rocks
    { "rocks_not_array", mapWith(R"("rocks": {"name": "A"})"), "/rocks" },
    { "rock_missing_name", withRocks(R"({"color": "#ffffff"})"), "/rocks/0", { "name" } },
    { "rock_duplicate_name", withRocks(R"({"name": "A"}, {"name": "B"}, {"name": "A"})"), "/rocks/2/name",
      { "A" } },
    { "rock_bad_colour", withRocks(R"({"name": "A", "color": "#12345g"})"), "/rocks/0/color" },
    { "rock_short_colour", withRocks(R"({"name": "A", "color": "#12345"})"), "/rocks/0/color" },
    { "rock_long_colour", withRocks(R"({"name": "A", "color": "#1234567"})"), "/rocks/0/color" },
    { "rock_colour_without_hash", withRocks(R"({"name": "A", "color": "1234567"})"), "/rocks/0/color" },
    { "rock_colour_name", withRocks(R"({"name": "A", "color": "red"})"), "/rocks/0/color" },
    { "rock_unknown_pattern", withRocks(R"({"name": "A", "pattern": "marble"})"), "/rocks/0/pattern",
      { "marble", "sandstone", "limestone", "gneiss" } },
    { "rock_pattern_capitalised", withRocks(R"({"name": "A", "pattern": "Sandstone"})"),
      "/rocks/0/pattern" },
    { "rock_negative_thickness", withRocks(R"({"name": "A", "thickness": -10})"), "/rocks/0/thickness" },
    { "rock_zero_thickness", withRocks(R"({"name": "A"}, {"name": "B", "thickness": 0})"),
      "/rocks/1/thickness" },
    // structures
    { "structures_not_array", mapWith(R"("structures": 1)"), "/structures" },
    { "structure_missing_type", withStructures(R"({"at": [1, 1], "dip": 10, "dip_direction": 0})"),
      "/structures/0", { "type" } },
    { "structure_unknown_type", withStructures(R"({"type": "horst", "at": [1, 1]})"), "/structures/0/type",
      { "dip-strike", "normal-fault" } },
    { "dip_strike_without_direction", withStructures(R"({"type": "dip-strike", "at": [1, 1], "dip": 10})"),
      "/structures/0", { "dip_direction", "strike" } },
    { "dip_strike_missing_at", withStructures(R"({"type": "dip-strike", "dip": 10, "dip_direction": 5})"),
      "/structures/0", { "at" } },
    { "dip_strike_missing_dip", withStructures(R"({"type": "dip-strike", "at": [1, 1], "dip_direction": 5})"),
      "/structures/0", { "dip" } },
    { "dip_95", withStructures(R"({"type": "dip-strike", "at": [1, 1], "dip": 95, "dip_direction": 5})"),
      "/structures/0/dip" },
    { "dip_minus_1", withStructures(R"({"type": "dip-strike", "at": [1, 1], "dip": -1, "dip_direction": 5})"),
      "/structures/0/dip" },
    { "dip_direction_400",
      withStructures(R"({"type": "dip-strike", "at": [1, 1], "dip": 10, "dip_direction": 400})"),
      "/structures/0/dip_direction" },
    { "dip_direction_negative",
      withStructures(R"({"type": "dip-strike", "at": [1, 1], "dip": 10, "dip_direction": -10})"),
      "/structures/0/dip_direction" },
    { "strike_400", withStructures(R"({"type": "dip-strike", "at": [1, 1], "dip": 10, "strike": 400})"),
      "/structures/0/strike" },
    { "strike_disagrees",
      withStructures(
        R"({"type": "dome", "at": [5, 5]}, {"type": "dip-strike", "at": [1, 1], "dip": 10, "dip_direction": 90, "strike": 90})"),
      "/structures/1/strike" },
    { "anticline_trace_one_point", withStructures(R"({"type": "anticline", "trace": [[0, 0]]})"),
      "/structures/0/trace" },
    { "syncline_trace_identical_points",
      withStructures(R"({"type": "syncline", "trace": [[2, 2], [2, 2], [2, 2]]})"), "/structures/0/trace" },
    { "anticline_missing_trace", withStructures(R"({"type": "anticline", "limb_dip": 10})"), "/structures/0",
      { "trace" } },
    { "anticline_limb_dip_120",
      withStructures(R"({"type": "anticline", "trace": [[0, 0], [5, 5]], "limb_dip": 120})"),
      "/structures/0/limb_dip" },
    { "dome_limb_dip_negative", withStructures(R"({"type": "dome", "at": [0, 0], "limb_dip": -5})"),
      "/structures/0/limb_dip" },
    { "basin_at_three_coordinates", withStructures(R"({"type": "basin", "at": [0, 0, 0]})"),
      "/structures/0/at" },
    { "fault_without_dip",
      withStructures(R"({"type": "normal-fault", "trace": [[0, 0], [5, 5]], "hanging_wall": "left"})"),
      "/structures/0", { "dip" } },
    { "fault_without_hanging_wall",
      withStructures(R"({"type": "reverse-fault", "trace": [[0, 0], [5, 5]], "dip": 40})"), "/structures/0",
      { "hanging_wall" } },
    { "fault_hanging_wall_up",
      withStructures(R"({"type": "normal-fault", "trace": [[0, 0], [5, 5]], "dip": 60, "hanging_wall": "up"})"),
      "/structures/0/hanging_wall", { "left", "right" } },
    { "fault_negative_throw",
      withStructures(
        R"({"type": "reverse-fault", "trace": [[0, 0], [5, 5]], "dip": 30, "hanging_wall": "right", "throw": -5})"),
      "/structures/0/throw" },
    { "fault_dip_91",
      withStructures(R"({"type": "normal-fault", "trace": [[0, 0], [5, 5]], "dip": 91, "hanging_wall": "left"})"),
      "/structures/0/dip" },
    // huge numbers
    { "huge_1e300_in_bounds", mapFrame(R"({"bounds": [0, 0, 1e300, 1], "bottom": -1})"), "/map/bounds/2",
      { "range" } },
    { "huge_1e300_in_point", withStrokes(R"({"pen": "contact", "points": [[0, 0], [1e300, 1]]})"),
      "/strokes/0/points/1/0", { "range" } },
    { "huge_just_above_limit", withStrokes(R"({"pen": "contact", "points": [[0, 0], [1, -1.000001e9]]})"),
      "/strokes/0/points/1/1", { "range" } },
    { "huge_integer_literal", mapFrame(R"({"bounds": [0, 0, 100000000000000000000000, 1], "bottom": -1})"),
      "/map/bounds/2" },
    { "huge_throw",
      withStructures(
        R"({"type": "normal-fault", "trace": [[0, 0], [5, 5]], "dip": 60, "hanging_wall": "left", "throw": 1e300})"),
      "/structures/0/throw" },
    { "throw_profile_one_entry",
      withStructures(R"({"type": "normal-fault", "trace": [[0, 0], [5, 5]], "dip": 60, "hanging_wall": "left",
        "throw_profile": [[-50, 10]]})"),
      "/structures/0/throw_profile", { "two" } },
    { "throw_profile_not_a_pair",
      withStructures(R"({"type": "normal-fault", "trace": [[0, 0], [5, 5]], "dip": 60, "hanging_wall": "left",
        "throw_profile": [[-50, 10], [-20, 12, 1]]})"),
      "/structures/0/throw_profile/1", { "[z, throw]" } },
    { "throw_profile_negative",
      withStructures(R"({"type": "normal-fault", "trace": [[0, 0], [5, 5]], "dip": 60, "hanging_wall": "left",
        "throw_profile": [[-50, 10], [-20, -1]]})"),
      "/structures/0/throw_profile/1/1", { "negative" } },
    { "throw_profile_depths_not_increasing",
      withStructures(R"({"type": "normal-fault", "trace": [[0, 0], [5, 5]], "dip": 60, "hanging_wall": "left",
        "throw_profile": [[-50, 10], [-50, 12]]})"),
      "/structures/0/throw_profile/1/0", { "increase" } },
    { "throw_profile_folds_the_wall",
      withStructures(R"({"type": "normal-fault", "trace": [[0, 0], [5, 5]], "dip": 60, "hanging_wall": "left",
        "throw_profile": [[-50, 40], [-40, 10]]})"),
      "/structures/0/throw_profile/1/1", { "depth" } },
    { "surface_points_empty",
      withStructures(R"({"type": "normal-fault", "trace": [[0, 0], [5, 5]], "dip": 60, "hanging_wall": "left",
        "surface_points": []})"),
      "/structures/0/surface_points", { "at least one" } },
    { "surface_points_not_a_triple",
      withStructures(R"({"type": "normal-fault", "trace": [[0, 0], [5, 5]], "dip": 60, "hanging_wall": "left",
        "surface_points": [[1, 2, 3], [1, 2]]})"),
      "/structures/0/surface_points/1", { "[x, y, z]" } },
    { "surface_points_not_a_number",
      withStructures(R"({"type": "reverse-fault", "trace": [[0, 0], [5, 5]], "dip": 60, "hanging_wall": "left",
        "surface_points": [[1, 2, 3], [1, "two", 3]]})"),
      "/structures/0/surface_points/1/1" },
    // 1e400 overflows a double: nlohmann rejects it while parsing (out_of_range 406),
    // so the reader reports it for the whole document.
    { "overflow_1e400", mapFrame(R"({"bounds": [0, 0, 1e400, 1], "bottom": -1})"), "", { "1e400" } },
    { "overflow_minus_1e400", withStrokes(R"({"pen": "contact", "points": [[0, 0], [-1e400, 1]]})"), "" },
    // depth limit
    { "nested_100_levels", nested(100, "1"), "" },
    { "nested_100_levels_inside_document", mapWith(R"("extra": )" + nested(100, "1")), "" },
    // column
    { "column_not_array", mapWith(R"("column": {"series": "S"})"), "/column" },
    { "column_missing_rocks", withColumn(R"({"series": "S"})"), "/column/0", { "rocks" } },
    { "column_empty_rocks", withColumn(R"({"series": "S", "rocks": []})"), "/column/0/rocks" },
    { "column_overlies_unknown",
      withColumn(R"({"series": "Lower", "rocks": ["A"]}, {"series": "Upper", "rocks": ["B"], "overlies": "Middle"})"),
      "/column/1/overlies", { "Middle" } },
    { "column_overlies_itself", withColumn(R"({"series": "Lower", "rocks": ["A"], "overlies": "Lower"})"),
      "/column/0/overlies" },
    { "column_rock_twice_in_series", withColumn(R"({"series": "Lower", "rocks": ["A", "B", "A"]})"),
      "/column/0/rocks/2", { "A" } },
    { "column_rock_twice_across_series",
      withColumn(R"({"series": "Lower", "rocks": ["A", "B"]}, {"series": "Upper", "rocks": ["C", "B"]})"),
      "/column/1/rocks/1", { "B" } },
    { "column_series_twice", withColumn(R"({"series": "S", "rocks": ["A"]}, {"series": "S", "rocks": ["B"]})"),
      "/column/1/series" },
    { "column_rock_number", withColumn(R"({"series": "S", "rocks": ["A", 3]})"), "/column/0/rocks/1" },
    // observations
    { "observations_not_object", withObservations("[]"), "/observations" },
    { "observation_contact_three_items", withObservations(R"({"contacts": [[1, 2, 3]]})"),
      "/observations/contacts/0" },
    { "observation_contact_z_string", withObservations(R"({"contacts": [[1, 2, 3, "A"], [1, 2, "3", "A"]]})"),
      "/observations/contacts/1/2" },
    { "observation_contact_rock_empty", withObservations(R"({"contacts": [[1, 2, 3, ""]]})"),
      "/observations/contacts/0/3" },
    { "observation_orientation_dip_out_of_range",
      withObservations(R"({"orientations": [[1, 2, 3, 181, 45, "A"]]})"), "/observations/orientations/0/3" },
    { "observation_orientation_direction_out_of_range",
      withObservations(R"({"orientations": [[1, 2, 3, 30, 361, "A"]]})"), "/observations/orientations/0/4" },
    { "observation_orientation_five_items", withObservations(R"({"orientations": [[1, 2, 3, 30, 40]]})"),
      "/observations/orientations/0" },
    { "observation_orientation_rock_number",
      withObservations(R"({"orientations": [[1, 2, 3, 30, 40, 7]]})"), "/observations/orientations/0/5" },
  };
}

class DocumentsMapMalformed : public testing::TestWithParam<MalformedCase>
{
};

TEST_P(DocumentsMapMalformed, ThrowsDocumentErrorAtPointer)
{
  const MalformedCase& c = GetParam();
  std::exception_ptr thrown;
  try
  {
    std::vector<std::string> warnings;
    parseMapDocument(c.text, BrokenName, &warnings);
  }
  catch (...)
  {
    thrown = std::current_exception();
  }
  ASSERT_TRUE(thrown) << "accepted: " << c.text;
  expectDocumentError(thrown, c, BrokenName);
}

INSTANTIATE_TEST_SUITE_P(
  Documents, DocumentsMapMalformed, testing::ValuesIn(malformedMapCases()), caseName);

TEST(DocumentsMapErrors, ErrorTextNamesFileAndPointer)
{
  try
  {
    parseMapDocument(withStrokes(R"({"pen": "contact", "points": [[0, 0], [1, 1], [2, 2]], "time": [0, 2, 1]})"),
      "dir/a.json");
    FAIL() << "accepted decreasing times";
  }
  catch (const DocumentError& e)
  {
    EXPECT_EQ(std::string(e.what()), "dir/a.json: /strokes/0/time/2: " + e.message());
  }
}

TEST(DocumentsMapErrors, NotJsonMessageGivesLineAndColumn)
{
  // The syntax error is the ']' on line 3.
  const std::string text = "{\n  \"format\": \"geosketch-map/1\",\n  \"map\": ]\n}";
  try
  {
    parseMapDocument(text, "lines.json");
    FAIL() << "accepted broken JSON";
  }
  catch (const DocumentError& e)
  {
    EXPECT_EQ(e.pointer(), "");
    EXPECT_NE(e.message().find("line 3"), std::string::npos) << e.message();
  }
}

TEST(DocumentsMapErrors, MissingFileIsADocumentError)
{
  const std::string path =
    (fs::path(testing::TempDir()) / "geosketch-no-such-folder-xyz" / "missing.json").string();
  try
  {
    readMapDocument(path);
    FAIL() << "read a missing file";
  }
  catch (const DocumentError& e)
  {
    EXPECT_EQ(e.pointer(), "");
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
}

TEST(DocumentsMapErrors, PointerTokensAreEscaped)
{
  EXPECT_EQ(appendPointer("/map", "a/b~c"), "/map/a~1b~0c");
  EXPECT_EQ(appendPointer("", 3), "/3");
  EXPECT_EQ(appendPointer("/strokes", 12), "/strokes/12");
}

// ---------------------------------------------------------------------------
// (b) valid map documents

TEST(DocumentsMapValid, WorkedExampleUnconformity)
{
  const std::string path = std::string(GEOSKETCH_SHARED_DIR) + "/examples/unconformity.json";
  std::vector<std::string> warnings;
  const MapDocument doc = readMapDocument(path, &warnings);
  EXPECT_TRUE(warnings.empty()) << warnings.front();

  EXPECT_EQ(doc.map.bounds.xmin, 0.0);
  EXPECT_EQ(doc.map.bounds.ymin, 0.0);
  EXPECT_EQ(doc.map.bounds.xmax, 2000.0);
  EXPECT_EQ(doc.map.bounds.ymax, 1000.0);
  EXPECT_EQ(doc.map.top, 0.0);
  EXPECT_EQ(doc.map.bottom, -500.0);
  EXPECT_EQ(doc.map.baseRock, "Shale");

  ASSERT_EQ(doc.rocks.size(), 3u);
  EXPECT_EQ(doc.rocks[1].name, "Limestone");
  EXPECT_EQ(doc.rocks[1].color.value_or(""), "#9fc5e8");
  EXPECT_EQ(doc.rocks[1].pattern.value_or(""), "limestone");
  EXPECT_FALSE(doc.rocks[1].thickness);

  ASSERT_EQ(doc.strokes.size(), 2u);
  EXPECT_EQ(doc.strokes[0].pen, Pen::Contact);
  EXPECT_EQ(doc.strokes[0].rock.value_or(""), "Sandstone");
  EXPECT_EQ(doc.strokes[0].side, Side::Unspecified);
  ASSERT_EQ(doc.strokes[0].points.size(), 40u);
  EXPECT_EQ(doc.strokes[0].points.front(), Point2(-50.0, 600.0));
  EXPECT_EQ(doc.strokes[0].points.back(), Point2(1400.0, 1050.0));
  EXPECT_TRUE(doc.strokes[0].time.empty());
  EXPECT_EQ(doc.strokes[1].rock.value_or(""), "Limestone");
  EXPECT_EQ(doc.strokes[1].side, Side::Right);
  EXPECT_EQ(doc.strokes[1].points.size(), 20u);

  ASSERT_EQ(doc.structures.size(), 2u);
  EXPECT_EQ(doc.structures[0].type, StructureType::DipStrike);
  EXPECT_EQ(doc.structures[0].at, Point2(1500.0, 300.0));
  EXPECT_EQ(doc.structures[0].dip, 20.0);
  EXPECT_EQ(doc.structures[0].dipDirection, 270.0);
  EXPECT_EQ(doc.structures[1].at, Point2(150.0, 850.0));
  EXPECT_EQ(doc.structures[1].dip, 5.0);
  EXPECT_EQ(doc.structures[1].dipDirection, 315.0);
  EXPECT_TRUE(doc.column.empty());
  EXPECT_TRUE(doc.contactObservations.empty());
}

TEST(DocumentsMapValid, UnknownKeysAreWarningsWithPointers)
{
  const std::string text = R"({
    "format": "geosketch-map/1",
    "author": "someone",
    "map": {"bounds": [0, 0, 10, 10], "bottom": -5, "colour": "red", "a/b~c": 1},
    "rocks": [{"name": "A", "age": 3}],
    "strokes": [
      {"pen": "contact", "points": [[0, 0], [1, 1]], "rock": "B"},
      {"pen": "symbol", "points": [[0, 0], [1, 1]], "rock": "B", "pressure": [1, 2]}
    ],
    "structures": [{"type": "dome", "at": [1, 1], "note": "x"}],
    "column": [{"series": "S", "rocks": ["A"], "colour": "blue"}],
    "observations": {"contacts": [], "wells": []}
  })";
  std::vector<std::string> warnings;
  const MapDocument doc = parseMapDocument(text, "warn.json", &warnings);

  const std::vector<std::string> pointers = { "/author", "/map/colour", "/map/a~1b~0c",
    "/rocks/0/age", "/strokes/1/rock", "/strokes/1/pressure", "/structures/0/note",
    "/column/0/colour", "/observations/wells" };
  EXPECT_EQ(warnings.size(), pointers.size());
  for (const auto& pointer : pointers)
  {
    bool found = false;
    for (const auto& w : warnings)
      found = found || w.find("warn.json: " + pointer + ":") != std::string::npos;
    EXPECT_TRUE(found) << "no warning for " << pointer;
  }
  // The known keys were still read; a symbol stroke carries no rock.
  EXPECT_EQ(doc.map.bounds.xmax, 10.0);
  ASSERT_EQ(doc.strokes.size(), 2u);
  EXPECT_EQ(doc.strokes[0].rock.value_or(""), "B");
  EXPECT_FALSE(doc.strokes[1].rock);
  EXPECT_EQ(doc.structures.size(), 1u);

  // Without a warnings list the document is read all the same.
  EXPECT_NO_THROW(parseMapDocument(text, "warn.json"));
}

TEST(DocumentsMapValid, StrikeAloneGivesDipDirection)
{
  const std::string text = withStructures(R"(
    {"type": "dip-strike", "at": [1, 1], "dip": 10, "strike": 300},
    {"type": "dip-strike", "at": [1, 1], "dip": 10, "strike": 0},
    {"type": "dip-strike", "at": [1, 1], "dip": 10, "strike": 270},
    {"type": "dip-strike", "at": [1, 1], "dip": 10, "strike": 45.5})");
  const MapDocument doc = parseMapDocument(text, "strike.json");
  ASSERT_EQ(doc.structures.size(), 4u);
  EXPECT_DOUBLE_EQ(doc.structures[0].dipDirection, 30.0);
  EXPECT_DOUBLE_EQ(doc.structures[1].dipDirection, 90.0);
  EXPECT_DOUBLE_EQ(doc.structures[2].dipDirection, 0.0);
  EXPECT_DOUBLE_EQ(doc.structures[3].dipDirection, 135.5);
  EXPECT_EQ(doc.structures[0].strike.value_or(-1), 300.0);
}

TEST(DocumentsMapValid, StrikeAgreeingWithDipDirectionIsAccepted)
{
  const std::string text = withStructures(R"(
    {"type": "dip-strike", "at": [1, 1], "dip": 10, "strike": 270, "dip_direction": 0},
    {"type": "dip-strike", "at": [1, 1], "dip": 10, "strike": 350, "dip_direction": 80},
    {"type": "dip-strike", "at": [1, 1], "dip": 10, "strike": 180, "dip_direction": 270})");
  const MapDocument doc = parseMapDocument(text, "strike.json");
  ASSERT_EQ(doc.structures.size(), 3u);
  EXPECT_EQ(doc.structures[0].dipDirection, 0.0);
  EXPECT_EQ(doc.structures[1].dipDirection, 80.0);
  EXPECT_EQ(doc.structures[2].dipDirection, 270.0);
}

TEST(DocumentsMapValid, Defaults)
{
  const std::string text = R"({"format": "geosketch-map/1", "map": {"bounds": [0, 0, 10, 10], "bottom": -400},
    "strokes": [{"pen": "contact", "points": [[0, 0], [1, 1]]}],
    "structures": [
      {"type": "anticline", "trace": [[0, 0], [5, 5]]},
      {"type": "dome", "at": [2, 2]},
      {"type": "normal-fault", "trace": [[0, 0], [5, 5]], "dip": 60, "hanging_wall": "left"}]})";
  const MapDocument doc = parseMapDocument(text, "defaults.json");
  EXPECT_EQ(doc.map.top, 0.0);
  EXPECT_EQ(doc.map.baseRock, "A");
  EXPECT_TRUE(doc.rocks.empty());
  EXPECT_TRUE(doc.column.empty());
  EXPECT_TRUE(doc.contactObservations.empty());
  EXPECT_TRUE(doc.orientationObservations.empty());
  ASSERT_EQ(doc.strokes.size(), 1u);
  EXPECT_FALSE(doc.strokes[0].rock);
  EXPECT_EQ(doc.strokes[0].side, Side::Unspecified);
  EXPECT_FALSE(doc.strokes[0].zoom);
  EXPECT_FALSE(doc.strokes[0].group);
  EXPECT_TRUE(doc.strokes[0].time.empty());
  ASSERT_EQ(doc.structures.size(), 3u);
  EXPECT_EQ(doc.structures[0].limbDip, 30.0);
  EXPECT_EQ(doc.structures[1].limbDip, 30.0);
  EXPECT_EQ(doc.structures[2].hangingWall, Side::Left);
  EXPECT_FALSE(doc.structures[2].throwValue);
  // 10% of top - bottom = 0.1 * 400
  EXPECT_DOUBLE_EQ(doc.defaultThrow(), 40.0);
}

TEST(DocumentsMapValid, LimitValuesAreAccepted)
{
  const std::string text = R"({"format": "geosketch-map/1",
    "map": {"bounds": [-1e9, -1e9, 1e9, 1e9], "top": 100, "bottom": 99.5},
    "strokes": [
      {"pen": "symbol", "points": [[0, 0], [0, 0], [1, 1]], "time": [0, 0, 0], "group": 2.0},
      {"pen": "base", "points": [[0, 0], [1, 1]], "group": -3}],
    "structures": [
      {"type": "dip-strike", "at": [1, 1], "dip": 0, "dip_direction": 0},
      {"type": "dip-strike", "at": [1, 1], "dip": 90, "dip_direction": 359.5},
      {"type": "syncline", "trace": [[0, 0], [5, 5]], "limb_dip": 90},
      {"type": "basin", "at": [0, 0], "limb_dip": 0},
      {"type": "reverse-fault", "trace": [[0, 0], [5, 5]], "dip": 90, "hanging_wall": "right", "throw": 0}],
    "observations": {"orientations": [[1, 2, 3, 90, 0, "A"]]}})";
  const MapDocument doc = parseMapDocument(text, "limits.json");
  EXPECT_EQ(doc.map.bounds.xmin, -1e9);
  EXPECT_EQ(doc.map.bounds.ymax, 1e9);
  ASSERT_EQ(doc.strokes.size(), 2u);
  EXPECT_EQ(doc.strokes[0].points.size(), 3u); // duplicates are kept in the document
  EXPECT_EQ(doc.strokes[0].group.value_or(0), 2);
  EXPECT_EQ(doc.strokes[1].group.value_or(0), -3);
  ASSERT_EQ(doc.structures.size(), 5u);
  EXPECT_EQ(doc.structures[1].dip, 90.0);
  EXPECT_EQ(doc.structures[1].dipDirection, 359.5);
  EXPECT_EQ(doc.structures[2].limbDip, 90.0);
  EXPECT_EQ(doc.structures[3].limbDip, 0.0);
  EXPECT_EQ(doc.structures[4].throwValue.value_or(-1), 0.0);
  ASSERT_EQ(doc.orientationObservations.size(), 1u);
  EXPECT_EQ(doc.orientationObservations[0].dip, 90.0);
}

TEST(DocumentsMapValid, ModeratelyNestedUnknownDataIsAccepted)
{
  std::vector<std::string> warnings;
  EXPECT_NO_THROW(parseMapDocument(mapWith(R"("extra": )" + nested(20, "1")), "n.json", &warnings));
  EXPECT_EQ(warnings.size(), 1u);
}

// ---------------------------------------------------------------------------
// (c) round trips

const std::string FullMapText = R"({
  "format": "geosketch-map/1",
  "map": {"bounds": [-100.5, 20, 900, 1000.25], "top": 50, "bottom": -450.5, "base_rock": "Basement"},
  "rocks": [
    {"name": "Basement", "color": "#112233", "pattern": "granite", "thickness": 200},
    {"name": "B", "color": "#AbCdEf"},
    {"name": "C", "pattern": "shale"},
    {"name": "D", "thickness": 0.125}
  ],
  "strokes": [
    {"pen": "contact", "rock": "B", "side": "left", "points": [[0.1, 0.2], [300.3, 400.4], [500, 1000.25]],
     "time": [0, 0.25, 0.25], "zoom": 0.75, "group": 7},
    {"pen": "contact", "side": "right", "points": [[0, 0], [1, 1]]},
    {"pen": "symbol", "points": [[1, 2], [3, 4]], "group": -2},
    {"pen": "base", "points": [[1, 2], [3, 4], [5, 7]], "time": [1, 2, 3]},
    {"pen": "angle", "points": [[1, 1], [2, 1]], "zoom": 2},
    {"pen": "cut", "points": [[0, 500], [900, 500]]}
  ],
  "structures": [
    {"type": "dip-strike", "at": [300, 500], "dip": 30, "dip_direction": 90},
    {"type": "dip-strike", "at": [10, 20], "dip": 45.5, "strike": 300},
    {"type": "anticline", "trace": [[0, 0], [100, 100]], "limb_dip": 40},
    {"type": "syncline", "trace": [[0, 100], [100, 0], [200, 50]]},
    {"type": "dome", "at": [50, 60], "limb_dip": 15},
    {"type": "basin", "at": [70, 80]},
    {"type": "normal-fault", "trace": [[500, 0], [500, 1000]], "dip": 60, "hanging_wall": "right", "throw": 40,
     "throw_profile": [[-400, 40], [-100.5, 2.25]], "surface_points": [[510.5, 20, -10.25], [560, 980, -120]]},
    {"type": "reverse-fault", "trace": [[0, 500], [900, 520]], "dip": 35, "hanging_wall": "left"}
  ],
  "column": [
    {"series": "Lower", "rocks": ["Basement", "B", "C"]},
    {"series": "Upper", "rocks": ["D"], "overlies": "Lower"}
  ],
  "observations": {
    "contacts": [[10, 20, -30, "B"], [1.5, 2.5, 3.5, "C"]],
    "orientations": [[100, 200, -50, 25, 135, "B"]]
  }
})";

void expectSameMap(const MapDocument& a, const MapDocument& b)
{
  EXPECT_EQ(a.map.bounds.xmin, b.map.bounds.xmin);
  EXPECT_EQ(a.map.bounds.ymin, b.map.bounds.ymin);
  EXPECT_EQ(a.map.bounds.xmax, b.map.bounds.xmax);
  EXPECT_EQ(a.map.bounds.ymax, b.map.bounds.ymax);
  EXPECT_EQ(a.map.top, b.map.top);
  EXPECT_EQ(a.map.bottom, b.map.bottom);
  EXPECT_EQ(a.map.baseRock, b.map.baseRock);

  ASSERT_EQ(a.rocks.size(), b.rocks.size());
  for (std::size_t i = 0; i < a.rocks.size(); ++i)
  {
    SCOPED_TRACE("rock " + std::to_string(i));
    EXPECT_EQ(a.rocks[i].name, b.rocks[i].name);
    EXPECT_EQ(a.rocks[i].color, b.rocks[i].color);
    EXPECT_EQ(a.rocks[i].pattern, b.rocks[i].pattern);
    EXPECT_EQ(a.rocks[i].thickness, b.rocks[i].thickness);
  }
  ASSERT_EQ(a.strokes.size(), b.strokes.size());
  for (std::size_t i = 0; i < a.strokes.size(); ++i)
  {
    SCOPED_TRACE("stroke " + std::to_string(i));
    const Stroke &s = a.strokes[i], &t = b.strokes[i];
    EXPECT_EQ(s.pen, t.pen);
    EXPECT_EQ(s.points, t.points);
    EXPECT_EQ(s.time, t.time);
    EXPECT_EQ(s.zoom, t.zoom);
    EXPECT_EQ(s.rock, t.rock);
    EXPECT_EQ(s.side, t.side);
    EXPECT_EQ(s.group, t.group);
  }
  ASSERT_EQ(a.structures.size(), b.structures.size());
  for (std::size_t i = 0; i < a.structures.size(); ++i)
  {
    SCOPED_TRACE("structure " + std::to_string(i));
    const Structure &s = a.structures[i], &t = b.structures[i];
    EXPECT_EQ(s.type, t.type);
    EXPECT_EQ(s.at, t.at);
    EXPECT_EQ(s.trace, t.trace);
    EXPECT_EQ(s.dip, t.dip);
    EXPECT_EQ(s.dipDirection, t.dipDirection);
    EXPECT_EQ(s.strike, t.strike);
    EXPECT_EQ(s.limbDip, t.limbDip);
    EXPECT_EQ(s.hangingWall, t.hangingWall);
    EXPECT_EQ(s.throwValue, t.throwValue);
    EXPECT_EQ(s.throwProfile, t.throwProfile);
    EXPECT_EQ(s.surfacePoints, t.surfacePoints);
  }
  ASSERT_EQ(a.column.size(), b.column.size());
  for (std::size_t i = 0; i < a.column.size(); ++i)
  {
    EXPECT_EQ(a.column[i].series, b.column[i].series);
    EXPECT_EQ(a.column[i].rocks, b.column[i].rocks);
    EXPECT_EQ(a.column[i].overlies, b.column[i].overlies);
  }
  ASSERT_EQ(a.contactObservations.size(), b.contactObservations.size());
  for (std::size_t i = 0; i < a.contactObservations.size(); ++i)
  {
    EXPECT_EQ(a.contactObservations[i].position, b.contactObservations[i].position);
    EXPECT_EQ(a.contactObservations[i].rock, b.contactObservations[i].rock);
  }
  ASSERT_EQ(a.orientationObservations.size(), b.orientationObservations.size());
  for (std::size_t i = 0; i < a.orientationObservations.size(); ++i)
  {
    const auto &o = a.orientationObservations[i], &p = b.orientationObservations[i];
    EXPECT_EQ(o.position, p.position);
    EXPECT_EQ(o.dip, p.dip);
    EXPECT_EQ(o.dipDirection, p.dipDirection);
    EXPECT_EQ(o.rock, p.rock);
  }
}

TEST(DocumentsMapRoundTrip, EveryKeySurvivesFormatAndParse)
{
  std::vector<std::string> warnings;
  const MapDocument first = parseMapDocument(FullMapText, "full.json", &warnings);
  EXPECT_TRUE(warnings.empty()) << warnings.front();

  // The first parse read every key (otherwise the round trip proves nothing).
  EXPECT_EQ(first.map.bounds.xmin, -100.5);
  EXPECT_EQ(first.map.bounds.ymax, 1000.25);
  EXPECT_EQ(first.map.top, 50.0);
  EXPECT_EQ(first.map.bottom, -450.5);
  EXPECT_EQ(first.map.baseRock, "Basement");
  ASSERT_EQ(first.rocks.size(), 4u);
  EXPECT_EQ(first.rocks[0].color.value_or(""), "#112233");
  EXPECT_EQ(first.rocks[0].pattern.value_or(""), "granite");
  EXPECT_EQ(first.rocks[0].thickness.value_or(0), 200.0);
  EXPECT_EQ(first.rocks[1].color.value_or(""), "#AbCdEf");
  EXPECT_EQ(first.rocks[3].thickness.value_or(0), 0.125);
  ASSERT_EQ(first.strokes.size(), 6u);
  const Stroke& s0 = first.strokes[0];
  EXPECT_EQ(s0.rock.value_or(""), "B");
  EXPECT_EQ(s0.side, Side::Left);
  EXPECT_EQ(s0.points[1], Point2(300.3, 400.4));
  EXPECT_EQ(s0.time, (std::vector<double>{ 0, 0.25, 0.25 }));
  EXPECT_EQ(s0.zoom.value_or(0), 0.75);
  EXPECT_EQ(s0.group.value_or(0), 7);
  EXPECT_EQ(first.strokes[1].side, Side::Right);
  EXPECT_EQ(first.strokes[2].pen, Pen::Symbol);
  EXPECT_EQ(first.strokes[2].group.value_or(0), -2);
  EXPECT_EQ(first.strokes[3].pen, Pen::Base);
  EXPECT_EQ(first.strokes[4].pen, Pen::Angle);
  EXPECT_EQ(first.strokes[4].zoom.value_or(0), 2.0);
  EXPECT_EQ(first.strokes[5].pen, Pen::Cut);
  ASSERT_EQ(first.structures.size(), 8u);
  EXPECT_EQ(first.structures[1].dipDirection, 30.0);
  EXPECT_EQ(first.structures[1].strike.value_or(0), 300.0);
  EXPECT_EQ(first.structures[1].dip, 45.5);
  EXPECT_EQ(first.structures[2].type, StructureType::Anticline);
  EXPECT_EQ(first.structures[2].limbDip, 40.0);
  EXPECT_EQ(first.structures[3].type, StructureType::Syncline);
  EXPECT_EQ(first.structures[3].trace.size(), 3u);
  EXPECT_EQ(first.structures[4].type, StructureType::Dome);
  EXPECT_EQ(first.structures[4].at, Point2(50, 60));
  EXPECT_EQ(first.structures[5].type, StructureType::Basin);
  EXPECT_EQ(first.structures[6].type, StructureType::NormalFault);
  EXPECT_EQ(first.structures[6].hangingWall, Side::Right);
  EXPECT_EQ(first.structures[6].throwValue.value_or(0), 40.0);
  EXPECT_EQ(first.structures[6].throwProfile,
    (std::vector<std::array<double, 2>>{ { -400.0, 40.0 }, { -100.5, 2.25 } }));
  EXPECT_TRUE(first.structures[7].throwProfile.empty());
  EXPECT_EQ(first.structures[6].surfacePoints,
    (std::vector<Point3>{ Point3(510.5, 20, -10.25), Point3(560, 980, -120) }));
  EXPECT_TRUE(first.structures[7].surfacePoints.empty());
  EXPECT_EQ(first.structures[7].type, StructureType::ReverseFault);
  EXPECT_EQ(first.structures[7].dip, 35.0);
  EXPECT_EQ(first.structures[7].hangingWall, Side::Left);
  EXPECT_FALSE(first.structures[7].throwValue);
  ASSERT_EQ(first.column.size(), 2u);
  EXPECT_EQ(first.column[0].rocks, (std::vector<std::string>{ "Basement", "B", "C" }));
  EXPECT_FALSE(first.column[0].overlies);
  EXPECT_EQ(first.column[1].overlies.value_or(""), "Lower");
  ASSERT_EQ(first.contactObservations.size(), 2u);
  EXPECT_EQ(first.contactObservations[1].position, Point3(1.5, 2.5, 3.5));
  EXPECT_EQ(first.contactObservations[1].rock, "C");
  ASSERT_EQ(first.orientationObservations.size(), 1u);
  EXPECT_EQ(first.orientationObservations[0].dip, 25.0);
  EXPECT_EQ(first.orientationObservations[0].dipDirection, 135.0);
  EXPECT_EQ(first.orientationObservations[0].rock, "B");

  const std::string text = formatMapDocument(first);
  warnings.clear();
  const MapDocument second = parseMapDocument(text, "formatted.json", &warnings);
  EXPECT_TRUE(warnings.empty());
  expectSameMap(first, second);
  // Formatting is stable.
  EXPECT_EQ(formatMapDocument(second), text);
}

TEST(DocumentsMapRoundTrip, UnrepresentableDecimalsSurviveExactly)
{
  const std::string text = withStrokes(
    R"({"pen": "contact", "points": [[0.1, 0.7], [1.0000000000000002, 123456.789012345678]], "time": [0.3, 0.30000000000000004]})");
  const MapDocument first = parseMapDocument(text, "decimals.json");
  const MapDocument second = parseMapDocument(formatMapDocument(first), "decimals.json");
  expectSameMap(first, second);
  EXPECT_EQ(second.strokes[0].points[1].x(), 1.0000000000000002);
  EXPECT_NE(second.strokes[0].time[0], second.strokes[0].time[1]);
}

// ---------------------------------------------------------------------------
// Section documents

const std::string SectionHead =
  R"({"format": "geosketch-section/1", "section": {"width": 1000, "height": 400, "depth": 600})";

std::string sectionWith(const std::string& members)
{
  return SectionHead + ", " + members + "}";
}

std::string sectionStrokes(const std::string& strokes)
{
  return sectionWith(R"("strokes": [)" + strokes + "]");
}

std::string sectionFrame(const std::string& section)
{
  return R"({"format": "geosketch-section/1", "section": )" + section + "}";
}

const std::string SpecSectionText = R"({
  "format": "geosketch-section/1",
  "section": {"width": 1000, "height": 400, "depth": 600},
  "layers": [
    {"pattern": "sandstone", "color": "#d9b26f"},
    {"pattern": "shale", "color": "#8a8f7a", "opacity": 1.0}
  ],
  "strokes": [
    {"op": "boundary", "points": [[0, 120], [500, 140], [1000, 120]]},
    {"op": "boundary", "points": [[0, 220], [1000, 230]]},
    {"op": "fold", "boundaries": [0, 1], "points": [[300, 200], [500, 300], [700, 200]]},
    {"op": "fault", "points": [[400, 400], [600, 0]], "force": [[700, 300], [760, 300]]},
    {"op": "texture", "layer": 1, "guides": [[[0, 250], [1000, 300]]]},
    {"op": "draw", "view": "top", "points": [[100, 50], [400, 300]], "color": "#1f5fd1", "width": 4}
  ]
})";

std::vector<MalformedCase> malformedSectionCases()
{
  const std::string boundary = R"({"op": "boundary", "points": [[0, 100], [1000, 100]]})";
  return {
    { "not_json", "{section}", "" },
    { "empty_input", "", "" },
    { "top_level_array", "[]", "" },
    { "wrong_format", R"({"format": "geosketch-map/1", "section": {"width": 1, "height": 1, "depth": 1}})",
      "/format", { "geosketch-section/1" } },
    { "missing_format", R"({"section": {"width": 1, "height": 1, "depth": 1}})", "" },
    { "missing_section", R"({"format": "geosketch-section/1"})", "", { "section" } },
    { "section_not_object", R"({"format": "geosketch-section/1", "section": [1000, 400, 600]})", "/section" },
    { "width_zero", sectionFrame(R"({"width": 0, "height": 400, "depth": 600})"), "/section/width" },
    { "height_negative", sectionFrame(R"({"width": 1000, "height": -4, "depth": 600})"), "/section/height" },
    { "depth_string", sectionFrame(R"({"width": 1000, "height": 400, "depth": "600"})"), "/section/depth" },
    { "missing_depth", sectionFrame(R"({"width": 1000, "height": 400})"), "/section", { "depth" } },
    { "width_huge", sectionFrame(R"({"width": 1e300, "height": 400, "depth": 600})"), "/section/width" },
    { "section_a_line", sectionFrame(R"({"width": 1000000, "height": 400, "depth": 600})"), "/section" },
    { "section_a_column", sectionFrame(R"({"width": 1, "height": 1001, "depth": 600})"), "/section" },
    { "layers_not_array", sectionWith(R"("layers": {"pattern": "shale"})"), "/layers" },
    { "layer_not_object", sectionWith(R"("layers": [{}, "shale"])"), "/layers/1" },
    { "layer_opacity_1_5", sectionWith(R"("layers": [{"pattern": "shale", "opacity": 1.5}])"),
      "/layers/0/opacity" },
    { "layer_opacity_negative", sectionWith(R"("layers": [{}, {"opacity": -0.1}])"), "/layers/1/opacity" },
    { "layer_unknown_pattern", sectionWith(R"("layers": [{"pattern": "marble"}])"), "/layers/0/pattern",
      { "sandstone", "gneiss" } },
    { "layer_bad_colour", sectionWith(R"("layers": [{"color": "#gg0000"}])"), "/layers/0/color" },
    { "strokes_not_array", sectionWith(R"("strokes": "boundary")"), "/strokes" },
    { "stroke_missing_op", sectionStrokes(R"({"points": [[0, 0], [1, 1]]})"), "/strokes/0", { "op" } },
    { "unknown_op", sectionStrokes(boundary + R"(, {"op": "erase", "points": [[0, 0], [1, 1]]})"),
      "/strokes/1/op", { "boundary", "draw" } },
    { "boundary_one_point", sectionStrokes(R"({"op": "boundary", "points": [[0, 100]]})"), "/strokes/0/points" },
    { "boundary_identical_points", sectionStrokes(R"({"op": "boundary", "points": [[5, 100], [5, 100]]})"),
      "/strokes/0/points" },
    { "boundary_missing_points", sectionStrokes(R"({"op": "boundary"})"), "/strokes/0", { "points" } },
    { "boundary_point_three_coordinates",
      sectionStrokes(R"({"op": "boundary", "points": [[0, 100], [500, 100, 0], [1000, 100]]})"),
      "/strokes/0/points/1" },
    { "redraw_without_boundary",
      sectionStrokes(boundary + R"(, {"op": "redraw", "points": [[0, 100], [1000, 120]]})"), "/strokes/1",
      { "boundary" } },
    { "redraw_negative_boundary",
      sectionStrokes(R"({"op": "redraw", "boundary": -1, "points": [[0, 100], [1000, 120]]})"),
      "/strokes/0/boundary" },
    { "redraw_fractional_boundary",
      sectionStrokes(R"({"op": "redraw", "boundary": 0.5, "points": [[0, 100], [1000, 120]]})"),
      "/strokes/0/boundary" },
    { "fold_boundaries_not_array",
      sectionStrokes(R"({"op": "fold", "boundaries": 0, "points": [[0, 100], [500, 200], [1000, 100]]})"),
      "/strokes/0/boundaries" },
    { "fold_negative_boundary",
      sectionStrokes(R"({"op": "fold", "boundaries": [0, -2], "points": [[0, 100], [500, 200], [1000, 100]]})"),
      "/strokes/0/boundaries/1" },
    { "fault_without_force", sectionStrokes(R"({"op": "fault", "points": [[400, 400], [600, 0]]})"),
      "/strokes/0", { "force" } },
    { "fault_force_one_point",
      sectionStrokes(R"({"op": "fault", "points": [[400, 400], [600, 0]], "force": [[700, 300]]})"),
      "/strokes/0/force" },
    { "fault_force_zero_length",
      sectionStrokes(R"({"op": "fault", "points": [[400, 400], [600, 0]], "force": [[700, 300], [700, 300]]})"),
      "/strokes/0/force" },
    { "fault_force_point_bad",
      sectionStrokes(R"({"op": "fault", "points": [[400, 400], [600, 0]], "force": [[700, 300], [760]]})"),
      "/strokes/0/force/1" },
    { "fault_one_point", sectionStrokes(R"({"op": "fault", "points": [[400, 400]], "force": [[700, 300], [760, 300]]})"),
      "/strokes/0/points" },
    { "texture_zero_guides", sectionStrokes(R"({"op": "texture", "layer": 0, "guides": []})"),
      "/strokes/0/guides" },
    { "texture_three_guides",
      sectionStrokes(
        R"({"op": "texture", "layer": 0, "guides": [[[0, 1], [2, 3]], [[0, 2], [2, 4]], [[0, 3], [2, 5]]]})"),
      "/strokes/0/guides" },
    { "texture_guide_one_point", sectionStrokes(R"({"op": "texture", "layer": 0, "guides": [[[0, 1]]]})"),
      "/strokes/0/guides/0" },
    { "texture_second_guide_bad",
      sectionStrokes(R"({"op": "texture", "layer": 0, "guides": [[[0, 1], [2, 3]], [[0, 1], [2, "3"]]]})"),
      "/strokes/0/guides/1/1/1" },
    { "texture_without_layer", sectionStrokes(R"({"op": "texture", "guides": [[[0, 1], [2, 3]]]})"),
      "/strokes/0", { "layer" } },
    { "texture_negative_layer", sectionStrokes(R"({"op": "texture", "layer": -1, "guides": [[[0, 1], [2, 3]]]})"),
      "/strokes/0/layer" },
    { "draw_unknown_view",
      sectionStrokes(R"({"op": "draw", "view": "bottom", "points": [[0, 0], [1, 1]]})"), "/strokes/0/view",
      { "top", "front", "side" } },
    { "draw_without_view", sectionStrokes(R"({"op": "draw", "points": [[0, 0], [1, 1]]})"), "/strokes/0",
      { "view" } },
    { "draw_bad_colour",
      sectionStrokes(R"({"op": "draw", "view": "top", "points": [[0, 0], [1, 1]], "color": "blue"})"),
      "/strokes/0/color" },
    { "draw_width_zero",
      sectionStrokes(R"({"op": "draw", "view": "side", "points": [[0, 0], [1, 1]], "width": 0})"),
      "/strokes/0/width" },
    { "draw_without_points", sectionStrokes(R"({"op": "draw", "view": "front"})"), "/strokes/0",
      { "points" } },
    { "nested_100_levels", sectionWith(R"("extra": )" + nested(100, "0")), "" },
  };
}

class SectionDocumentsMalformed : public testing::TestWithParam<MalformedCase>
{
};

TEST_P(SectionDocumentsMalformed, ThrowsDocumentErrorAtPointer)
{
  const MalformedCase& c = GetParam();
  const std::string name = "sections/broken-section.json";
  std::exception_ptr thrown;
  try
  {
    std::vector<std::string> warnings;
    parseSectionDocument(c.text, name, &warnings);
  }
  catch (...)
  {
    thrown = std::current_exception();
  }
  ASSERT_TRUE(thrown) << "accepted: " << c.text;
  expectDocumentError(thrown, c, name);
}

INSTANTIATE_TEST_SUITE_P(
  Section, SectionDocumentsMalformed, testing::ValuesIn(malformedSectionCases()), caseName);

TEST(SectionDocuments, SpecificationExampleParses)
{
  std::vector<std::string> warnings;
  const SectionDocument doc = parseSectionDocument(SpecSectionText, "spec.json", &warnings);
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(doc.section.width, 1000.0);
  EXPECT_EQ(doc.section.height, 400.0);
  EXPECT_EQ(doc.section.depth, 600.0);
  ASSERT_EQ(doc.layers.size(), 2u);
  EXPECT_EQ(doc.layers[0].pattern.value_or(""), "sandstone");
  EXPECT_EQ(doc.layers[0].color.value_or(""), "#d9b26f");
  EXPECT_EQ(doc.layers[0].opacity, 1.0);
  EXPECT_EQ(doc.layers[1].pattern.value_or(""), "shale");
  ASSERT_EQ(doc.strokes.size(), 6u);
  EXPECT_EQ(doc.strokes[0].op, SectionOp::Boundary);
  EXPECT_EQ(doc.strokes[0].points.size(), 3u);
  EXPECT_EQ(doc.strokes[0].points[1], Point2(500, 140));
  EXPECT_EQ(doc.strokes[2].op, SectionOp::Fold);
  EXPECT_FALSE(doc.strokes[2].allBoundaries);
  EXPECT_EQ(doc.strokes[2].boundaries, (std::vector<int>{ 0, 1 }));
  EXPECT_EQ(doc.strokes[3].op, SectionOp::Fault);
  EXPECT_EQ(doc.strokes[3].forceFrom, Point2(700, 300));
  EXPECT_EQ(doc.strokes[3].forceTo, Point2(760, 300));
  EXPECT_EQ(doc.strokes[3].points.size(), 2u);
  EXPECT_EQ(doc.strokes[4].op, SectionOp::Texture);
  EXPECT_EQ(doc.strokes[4].layer, 1);
  ASSERT_EQ(doc.strokes[4].guides.size(), 1u);
  EXPECT_EQ(doc.strokes[4].guides[0].back(), Point2(1000, 300));
  EXPECT_TRUE(doc.strokes[4].points.empty());
  EXPECT_EQ(doc.strokes[5].op, SectionOp::Draw);
  EXPECT_EQ(doc.strokes[5].view, DrawView::Top);
  EXPECT_EQ(doc.strokes[5].color, "#1f5fd1");
  EXPECT_EQ(doc.strokes[5].width, 4.0);
}

TEST(SectionDocuments, DefaultsAndWarnings)
{
  const std::string text = sectionWith(R"("units": "m",
    "layers": [{}],
    "strokes": [
      {"op": "fold", "points": [[0, 1], [5, 3], [10, 1]]},
      {"op": "draw", "view": "side", "points": [[0, 0], [1, 1]]},
      {"op": "boundary", "points": [[0, 1], [10, 1]], "color": "#000000"}])");
  std::vector<std::string> warnings;
  const SectionDocument doc = parseSectionDocument(text, "s.json", &warnings);
  ASSERT_EQ(doc.layers.size(), 1u);
  EXPECT_FALSE(doc.layers[0].pattern);
  EXPECT_FALSE(doc.layers[0].color);
  EXPECT_EQ(doc.layers[0].opacity, 1.0);
  ASSERT_EQ(doc.strokes.size(), 3u);
  EXPECT_TRUE(doc.strokes[0].allBoundaries);
  EXPECT_TRUE(doc.strokes[0].boundaries.empty());
  EXPECT_EQ(doc.strokes[1].view, DrawView::Side);
  EXPECT_EQ(doc.strokes[1].color, "#000000");
  EXPECT_EQ(doc.strokes[1].width, 1.0);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("s.json: /units:"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[1].find("s.json: /strokes/2/color:"), std::string::npos) << warnings[1];
}

void expectSameSection(const SectionDocument& a, const SectionDocument& b)
{
  EXPECT_EQ(a.section.width, b.section.width);
  EXPECT_EQ(a.section.height, b.section.height);
  EXPECT_EQ(a.section.depth, b.section.depth);
  ASSERT_EQ(a.layers.size(), b.layers.size());
  for (std::size_t i = 0; i < a.layers.size(); ++i)
  {
    SCOPED_TRACE("layer " + std::to_string(i));
    EXPECT_EQ(a.layers[i].pattern, b.layers[i].pattern);
    EXPECT_EQ(a.layers[i].color, b.layers[i].color);
    EXPECT_EQ(a.layers[i].opacity, b.layers[i].opacity);
  }
  ASSERT_EQ(a.strokes.size(), b.strokes.size());
  for (std::size_t i = 0; i < a.strokes.size(); ++i)
  {
    SCOPED_TRACE("stroke " + std::to_string(i));
    const SectionStroke &s = a.strokes[i], &t = b.strokes[i];
    EXPECT_EQ(s.op, t.op);
    EXPECT_EQ(s.points, t.points);
    EXPECT_EQ(s.boundary, t.boundary);
    EXPECT_EQ(s.boundaries, t.boundaries);
    EXPECT_EQ(s.allBoundaries, t.allBoundaries);
    EXPECT_EQ(s.forceFrom, t.forceFrom);
    EXPECT_EQ(s.forceTo, t.forceTo);
    EXPECT_EQ(s.layer, t.layer);
    EXPECT_EQ(s.guides, t.guides);
    EXPECT_EQ(s.view, t.view);
    EXPECT_EQ(s.color, t.color);
    EXPECT_EQ(s.width, t.width);
  }
}

TEST(SectionDocuments, RoundTripEveryKey)
{
  const std::string text = R"({
    "format": "geosketch-section/1",
    "section": {"width": 1200.5, "height": 400.25, "depth": 0.1},
    "layers": [
      {"pattern": "limestone", "color": "#A0B0C0", "opacity": 0.3},
      {"pattern": "coal"},
      {"color": "#000001"},
      {}
    ],
    "strokes": [
      {"op": "boundary", "points": [[0, 120.1], [500, 140], [1200.5, 120]]},
      {"op": "redraw", "boundary": 3, "points": [[0, 1], [5, 2]]},
      {"op": "fold", "boundaries": [2, 0], "points": [[300, 200], [500, 300], [700, 200]]},
      {"op": "fold", "boundaries": [], "points": [[1, 1], [2, 2]]},
      {"op": "fold", "points": [[1, 1], [2, 3], [3, 1]]},
      {"op": "fault", "points": [[400, 400], [600, 0]], "force": [[700.5, 300], [760, 300.25]]},
      {"op": "texture", "layer": 1, "guides": [[[0, 250], [1000, 300]]]},
      {"op": "texture", "layer": 2, "guides": [[[0, 250], [1000, 300]], [[0, 270], [500, 280], [1000, 330]]]},
      {"op": "draw", "view": "top", "points": [[100, 50], [400, 300]], "color": "#1f5fd1", "width": 4},
      {"op": "draw", "view": "front", "points": [[1, 5], [4, 3]], "width": 0.5},
      {"op": "draw", "view": "side", "points": [[1, 5], [4, 3]], "color": "#ffffff"}
    ]
  })";
  std::vector<std::string> warnings;
  const SectionDocument first = parseSectionDocument(text, "full-section.json", &warnings);
  EXPECT_TRUE(warnings.empty());
  // Every key was read.
  EXPECT_EQ(first.section.depth, 0.1);
  ASSERT_EQ(first.layers.size(), 4u);
  EXPECT_EQ(first.layers[0].opacity, 0.3);
  EXPECT_EQ(first.layers[0].color.value_or(""), "#A0B0C0");
  EXPECT_EQ(first.layers[1].pattern.value_or(""), "coal");
  ASSERT_EQ(first.strokes.size(), 11u);
  EXPECT_EQ(first.strokes[1].op, SectionOp::Redraw);
  EXPECT_EQ(first.strokes[1].boundary, 3);
  EXPECT_EQ(first.strokes[2].boundaries, (std::vector<int>{ 2, 0 }));
  EXPECT_FALSE(first.strokes[3].allBoundaries);
  EXPECT_TRUE(first.strokes[3].boundaries.empty());
  EXPECT_TRUE(first.strokes[4].allBoundaries);
  EXPECT_EQ(first.strokes[5].forceTo, Point2(760, 300.25));
  EXPECT_EQ(first.strokes[7].layer, 2);
  ASSERT_EQ(first.strokes[7].guides.size(), 2u);
  EXPECT_EQ(first.strokes[7].guides[1].size(), 3u);
  EXPECT_EQ(first.strokes[9].view, DrawView::Front);
  EXPECT_EQ(first.strokes[9].width, 0.5);
  EXPECT_EQ(first.strokes[9].color, "#000000");
  EXPECT_EQ(first.strokes[10].color, "#ffffff");

  const std::string formatted = formatSectionDocument(first);
  warnings.clear();
  const SectionDocument second = parseSectionDocument(formatted, "formatted-section.json", &warnings);
  EXPECT_TRUE(warnings.empty());
  expectSameSection(first, second);
  EXPECT_EQ(formatSectionDocument(second), formatted);
}

// ---------------------------------------------------------------------------
// (e) atomic writing

class DocumentsWrite : public testing::Test
{
protected:
  void SetUp() override
  {
    std::random_device device;
    Folder = fs::path(testing::TempDir()) /
      ("geosketch-documents-write-" + std::to_string(device()) + "-" +
        testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(Folder);
    ASSERT_TRUE(fs::create_directories(Folder));
  }
  void TearDown() override
  {
    std::error_code ignored;
    fs::remove_all(Folder, ignored);
  }

  std::vector<std::string> entries() const
  {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(Folder))
      names.push_back(entry.path().filename().string());
    return names;
  }

  static std::string contents(const fs::path& path)
  {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
  }

  void expectNoTemporaryFiles() const
  {
    for (const auto& name : entries())
      EXPECT_EQ(name.find(".tmp"), std::string::npos) << "left behind: " << name;
  }

  fs::path Folder;
};

TEST_F(DocumentsWrite, MapDocumentIsWrittenAtomically)
{
  const MapDocument doc = parseMapDocument(FullMapText, "full.json");
  const fs::path path = Folder / "map.json";
  writeMapDocument(doc, path.string());
  ASSERT_TRUE(fs::exists(path));
  EXPECT_EQ(contents(path), formatMapDocument(doc));
  EXPECT_EQ(entries(), (std::vector<std::string>{ "map.json" }));
  expectNoTemporaryFiles();
  expectSameMap(doc, readMapDocument(path.string()));

  // Overwriting replaces the content and still leaves one file.
  MapDocument smaller = doc;
  smaller.strokes.resize(1);
  smaller.map.baseRock = "Other";
  writeMapDocument(smaller, path.string());
  EXPECT_EQ(contents(path), formatMapDocument(smaller));
  EXPECT_EQ(readMapDocument(path.string()).map.baseRock, "Other");
  EXPECT_EQ(entries(), (std::vector<std::string>{ "map.json" }));
  expectNoTemporaryFiles();
}

TEST_F(DocumentsWrite, MapDocumentIntoMissingFolderFailsCleanly)
{
  const MapDocument doc = parseMapDocument(FullMapText, "full.json");
  const fs::path path = Folder / "missing" / "map.json";
  EXPECT_THROW(writeMapDocument(doc, path.string()), std::runtime_error);
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(entries().empty());
}

TEST_F(DocumentsWrite, SectionDocumentIsWrittenAtomically)
{
  const SectionDocument doc = parseSectionDocument(SpecSectionText, "spec.json");
  const fs::path path = Folder / "section.json";
  writeSectionDocument(doc, path.string());
  ASSERT_TRUE(fs::exists(path));
  EXPECT_EQ(contents(path), formatSectionDocument(doc));
  EXPECT_EQ(entries(), (std::vector<std::string>{ "section.json" }));
  expectNoTemporaryFiles();
  expectSameSection(doc, readSectionDocument(path.string()));
}
}
}
