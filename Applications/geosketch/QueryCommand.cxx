// `geosketch query MAP.json [--points FILE]`: the rock at each point, asked
// of the implicit model itself (cli.md). "x y z" per line in, one rock name
// per line out; "-" outside the model box, "?" where the series the point
// lies in could not be built (unordered, or no solution).
#include "CommandLine.h"
#include "Progress.h"

#include "DocumentError.h"
#include "MapDocumentIO.h"
#include "MapModeller.h"

#include <vtkSMPTools.h>

#include <CLI/CLI.hpp>

#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

namespace geosketch::cli
{
namespace
{
std::vector<Point3> readPoints(std::istream& in, const std::string& name)
{
  std::vector<Point3> points;
  for (const std::vector<double>& row : readNumberRows(in, name, 3, "\"x y z\""))
    points.emplace_back(row[0], row[1], row[2]);
  return points;
}

/// rockAt for many points, in parallel (vtkSMPTools), in 50 pieces so that
/// the progress bar moves.
void classifyPoints(const GeologicModel& model, const std::vector<Point3>& points, std::vector<int>& rocks)
{
  rocks.assign(points.size(), GeologicModel::Undecided);
  Progress progress("classifying " + std::to_string(points.size()) + " points");
  const std::size_t pieces = 50, n = points.size();
  for (std::size_t k = 0; k < pieces; ++k)
  {
    const vtkIdType from = static_cast<vtkIdType>(n * k / pieces), to = static_cast<vtkIdType>(n * (k + 1) / pieces);
    vtkSMPTools::For(from, to, 256,
      [&](vtkIdType begin, vtkIdType end)
      {
        model.classify(points.data() + begin, static_cast<std::size_t>(end - begin), rocks.data() + begin);
      });
    progress.update(double(k + 1) / pieces);
  }
}
}

void addQueryCommand(CLI::App& app, std::function<int()>& run)
{
  auto path = std::make_shared<std::string>();
  auto pointsPath = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("query",
    "The rock at points, from the implicit geologic model of a map: \"x y z\" per line in "
    "(stdin by default), one rock name per line out; \"-\" for a point outside the model box, "
    "\"?\" for a point in a series that could not be built.");
  cmd->add_option("MAP.json", *path, "a geosketch-map/1 document")->required();
  cmd->add_option("--points", *pointsPath, "a file of points, \"x y z\" per line (default: stdin)");
  cmd->callback(
    [path, pointsPath, &run]()
    {
      run = [path, pointsPath]()
      {
        std::vector<Point3> points;
        if (pointsPath->empty())
          points = readPoints(std::cin, "<stdin>");
        else
        {
          std::ifstream file(*pointsPath);
          if (!file)
            throw DocumentError(*pointsPath, "", "cannot be opened");
          points = readPoints(file, *pointsPath);
        }
        std::vector<std::string> warnings;
        MapDocument document = readMapDocument(*path, &warnings);
        geosketch::MapModel m;
        {
          Progress progress("modelling " + *path);
          m = modelMap(std::move(document));
          progress.finish();
        }
        printWarnings(warnings);
        printWarnings(m.interpretation->warnings);
        printWarnings(m.report->warnings);
        printWarnings(m.report->errors);
        if (!m.anythingBuilt())
        {
          std::cerr << "error: " << *path << ": no series of the map could be modelled\n";
          return NothingBuilt;
        }
        std::vector<int> rocks;
        classifyPoints(*m.model, points, rocks);
        std::string out;
        for (int r : rocks)
        {
          if (r == GeologicModel::Outside)
            out += "-";
          else if (r == GeologicModel::Undecided)
            out += "?";
          else
            out += m.model->rockNames()[static_cast<std::size_t>(r)];
          out += '\n';
        }
        std::cout << out << std::flush;
        return Done;
      };
    });
}
}
