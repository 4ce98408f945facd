// `geosketch query` for a model built with other choices than the default
// ones, to compare them on the same data: --unit-gradients (orientations'
// gradients not lengthened by the rocks' local thickness) and
// --no-monotone-check (the series' field not checked for turning against its
// orientations). Usage, as Scripts/peers/claudius.py calls `geosketch`:
//
//   QueryModelVariant [--unit-gradients] [--no-monotone-check] query MAP.json < points
//
// "x y z" per line in, one rock name per line out ("-" outside the model
// box, "?" in a series that could not be built); the build's warnings on
// stderr.
#include "DocumentError.h"
#include "GeologicModel.h"
#include "MapDocumentIO.h"
#include "MapInterpretation.h"

#include <cstring>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

int main(int argc, char** argv)
{
  using namespace geosketch;
  const auto usage = [&]()
  {
    std::cerr << "usage: " << argv[0] << " [--unit-gradients] [--no-monotone-check] query MAP.json < points\n";
    return 2;
  };
  GeologicModelOptions options;
  std::string path;
  bool query = false;
  for (int a = 1; a < argc; ++a)
  {
    if (!std::strcmp(argv[a], "--unit-gradients"))
      options.thicknessGradients = false;
    else if (!std::strcmp(argv[a], "--no-monotone-check"))
      options.monotoneProbes = 0;
    else if (!std::strcmp(argv[a], "query") && !query)
      query = true;
    else if (query && path.empty())
      path = argv[a];
    else
      return usage();
  }
  if (path.empty())
    return usage();
  try
  {
    std::vector<Point3> points;
    std::string line;
    for (std::size_t row = 1; std::getline(std::cin, line); ++row)
    {
      std::istringstream in(line);
      double x, y, z;
      if (!(in >> x >> y >> z))
      {
        if (line.find_first_not_of(" \t\r") == std::string::npos)
          continue;
        std::cerr << "error: <stdin>: line " << row << ": not \"x y z\"\n";
        return 1;
      }
      points.emplace_back(x, y, z);
    }
    std::vector<std::string> warnings;
    const MapDocument document = readMapDocument(path, &warnings);
    const MapInterpretation interpretation = interpretMap(document);
    GeologicModelReport report;
    const GeologicModel model = GeologicModel::build(document, interpretation, &report, options);
    for (const auto& w : report.warnings)
      std::cerr << "warning: " << w << "\n";
    for (const auto& e : report.errors)
      std::cerr << "error: " << e << "\n";
    std::vector<int> rocks(points.size());
    model.classify(points.data(), points.size(), rocks.data());
    std::string out;
    for (const int r : rocks)
    {
      out += r == GeologicModel::Outside ? "-"
        : r == GeologicModel::Undecided  ? "?"
                                         : model.rockNames()[static_cast<std::size_t>(r)];
      out += '\n';
    }
    std::cout << out;
  }
  catch (const DocumentError& e)
  {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
