#include "RockSolidVtpFile.h"

#include "vtkDataCompressor.h"
#include "vtkNew.h"
#include "vtkXMLPolyDataWriter.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <locale>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace geosketch::cli
{
namespace
{
/// vtkXMLWriter's block of uncompressed data.
constexpr std::size_t BlockSize = 32768;

/// `size` bytes of an array's data, made a block at a time: fill(first,
/// count, out) writes bytes [first, first + count) to out.
struct ArrayBytes
{
  std::size_t size = 0;
  std::function<void(std::size_t, std::size_t, unsigned char*)> fill;
};

ArrayBytes contiguous(const void* data, std::size_t size)
{
  const auto* bytes = static_cast<const unsigned char*>(data);
  return { size, [bytes](std::size_t first, std::size_t count, unsigned char* out) { std::memcpy(out, bytes + first, count); } };
}

ArrayBytes repeatedBytes(const std::vector<unsigned char>& pattern, std::size_t count)
{
  // (The pattern repeated over a block and one more pattern: a block from
  // any byte of it is one copy.)
  const std::size_t length = pattern.size();
  std::vector<unsigned char> tiled;
  tiled.reserve(BlockSize + 2 * length);
  while (tiled.size() < BlockSize + length)
    tiled.insert(tiled.end(), pattern.begin(), pattern.end());
  return { length * count,
    [tiled = std::move(tiled), length](std::size_t first, std::size_t n, unsigned char* out)
    { std::memcpy(out, tiled.data() + first % length, n); } };
}

/// `value`'s bytes `count` times.
template <class T>
ArrayBytes repeated(const T& value, std::size_t count)
{
  std::vector<unsigned char> one(sizeof(T));
  std::memcpy(one.data(), &value, sizeof(T));
  return repeatedBytes(one, count);
}

/// A string array's bytes: each string and its terminating 0, one after
/// another (vtkXMLWriter cuts the stream into blocks wherever they fall).
ArrayBytes repeatedString(const std::string& text, std::size_t count)
{
  std::vector<unsigned char> pattern(text.begin(), text.end());
  pattern.push_back(0);
  return repeatedBytes(pattern, count);
}

/// The compression header (UInt32: blocks, block size, the last block's
/// size when partial, each block's compressed size) and the LZ4 blocks.
void appended(const ArrayBytes& data, vtkDataCompressor& compressor, std::vector<unsigned char>& raw,
  std::vector<unsigned char>& packed, std::vector<unsigned char>& out, const std::filesystem::path& file)
{
  const std::size_t full = data.size / BlockSize, last = data.size % BlockSize, blocks = full + (last ? 1 : 0);
  if (blocks > std::numeric_limits<std::uint32_t>::max())
    throw std::runtime_error(file.string() + ": an array too large for the file's 32-bit block headers");
  std::vector<std::uint32_t> header(3 + blocks);
  header[0] = static_cast<std::uint32_t>(blocks);
  header[1] = static_cast<std::uint32_t>(BlockSize);
  header[2] = static_cast<std::uint32_t>(last);
  out.assign(header.size() * sizeof(std::uint32_t), 0);
  raw.resize(BlockSize);
  packed.resize(compressor.GetMaximumCompressionSpace(BlockSize));
  for (std::size_t b = 0; b < blocks; ++b)
  {
    const std::size_t n = b < full ? BlockSize : last;
    data.fill(b * BlockSize, n, raw.data());
    const std::size_t size = compressor.Compress(raw.data(), n, packed.data(), packed.size());
    if (size == 0)
      throw std::runtime_error(file.string() + ": a block of data could not be compressed");
    header[3 + b] = static_cast<std::uint32_t>(size);
    out.insert(out.end(), packed.begin(), packed.begin() + static_cast<std::ptrdiff_t>(size));
  }
  std::memcpy(out.data(), header.data(), header.size() * sizeof(std::uint32_t)); // (little endian, as the file says)
}

/// A number as vtkXMLWriter writes an attribute (11 significant digits).
std::string number(double v)
{
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s.precision(11);
  s << v;
  return s.str();
}

/// name="value" as vtkXMLWriter writes the attributes it fills in after
/// the data (a range, an offset, a count): the quoted value padded with
/// spaces to 22 characters.
std::string padded(const char* name, const std::string& value)
{
  std::string out = std::string(name) + "=\"" + value + "\"";
  if (value.size() + 2 < 22)
    out.append(22 - (value.size() + 2), ' ');
  return out;
}

struct ArrayEntry
{
  std::string element; // the line but its offset
  ArrayBytes data;
  std::size_t appendedSize = 0; // its header and blocks in the file
};

/// The smallest and largest Euclidean norm of the tuples (vtkDataArray's
/// range of a vector array), from their squares.
template <class Tuple>
std::pair<double, double> normRange(const Tuple* tuples, std::size_t count)
{
  double low = std::numeric_limits<double>::max(), high = std::numeric_limits<double>::lowest();
  for (std::size_t i = 0; i < count; ++i)
  {
    double s = 0;
    for (int c = 0; c < 3; ++c)
    {
      const double x = static_cast<double>(tuples[i][c]);
      s += x * x;
    }
    low = std::min(low, s);
    high = std::max(high, s);
  }
  return { std::sqrt(low), std::sqrt(high) };
}
}

bool writeRockSolidVtp(const RockSolid& solid, const LegendRock& rock, const std::filesystem::path& file)
{
  const TriangleMesh& mesh = solid.mesh;
  const std::size_t points = mesh.points.size(), triangles = mesh.triangles.size();
  // (Ids and offsets that 32 bits hold, as rockSolidBlock's cells convert
  // them: else 64-bit ones, left to VTK's writer.)
  std::int64_t largest = 0;
  for (const auto& t : mesh.triangles)
    largest = std::max({ largest, t[0], t[1], t[2] });
  if (points == 0 || triangles == 0 || largest > std::numeric_limits<std::int32_t>::max() ||
    3 * static_cast<std::uint64_t>(triangles) > static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max()))
    return false;
  // (The LZ4 compressor of a writer set up as the blocks' writer is, at
  // the level it gives it.)
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetCompressorTypeToLZ4();
  vtkDataCompressor* compressor = writer->GetCompressor();
  if (!compressor)
    throw std::runtime_error(file.string() + ": VTK has no LZ4 compressor");

  std::vector<ArrayEntry> field, cells, pointArrays, topology;
  auto numeric = [&](std::vector<ArrayEntry>& to, const char* type, const char* name, int components, bool tuples,
                   const std::string& low, const std::string& high, const ArrayBytes& data)
  {
    std::string line = std::string("<DataArray type=\"") + type + "\" Name=\"" + name + "\"";
    if (components > 1)
      line += " NumberOfComponents=\"" + std::to_string(components) + "\"";
    if (tuples)
      line += " NumberOfTuples=\"1\"";
    line += " format=\"appended\" " + padded("RangeMin", low) + " " + padded("RangeMax", high) + " ";
    to.push_back({ std::move(line), data });
  };
  auto strings = [&](std::vector<ArrayEntry>& to, const char* name, bool tuples, const ArrayBytes& data)
  {
    std::string line = std::string("<Array type=\"String\" Name=\"") + name + "\"";
    if (tuples)
      line += " NumberOfTuples=\"1\"";
    line += " format=\"appended\" ";
    to.push_back({ std::move(line), data });
  };

  // Field data: Volume, AgeRank, Color, Pattern (addRockArrays).
  numeric(field, "Float64", "Volume", 1, true, number(solid.volume), number(solid.volume), repeated(solid.volume, 1));
  const std::int32_t ageRank = rock.ageRank;
  numeric(field, "Int32", "AgeRank", 1, true, number(ageRank), number(ageRank), repeated(ageRank, 1));
  const double color[1][3] = { { rock.color[0], rock.color[1], rock.color[2] } };
  const auto colorRange = normRange(color, 1);
  numeric(field, "Float64", "Color", 3, true, number(colorRange.first), number(colorRange.second), contiguous(color, sizeof(color)));
  strings(field, "Pattern", true, repeatedString(rock.pattern, 1));

  // Cell data: rock, series, color.
  strings(cells, "rock", false, repeatedString(rock.name, triangles));
  const std::int32_t series = rock.series;
  numeric(cells, "Int32", "series", 1, false, number(series), number(series), repeated(series, triangles));
  unsigned char rgb[1][3];
  for (int c = 0; c < 3; ++c)
    rgb[0][c] = static_cast<unsigned char>(std::lround(std::clamp(rock.color[static_cast<std::size_t>(c)], 0.0, 1.0) * 255.0));
  const auto rgbRange = normRange(rgb, 1);
  numeric(cells, "UInt8", "color", 3, false, number(rgbRange.first), number(rgbRange.second),
    repeatedBytes({ rgb[0][0], rgb[0][1], rgb[0][2] }, triangles));

  // Points.
  static_assert(sizeof(Point3) == 3 * sizeof(double), "Point3 is three packed doubles");
  const auto* coordinates = reinterpret_cast<const double(*)[3]>(mesh.points.data());
  const auto pointRange = normRange(coordinates, points);
  numeric(pointArrays, "Float64", "Points", 3, false, number(pointRange.first), number(pointRange.second),
    contiguous(mesh.points.data(), points * sizeof(Point3)));

  // Verts, lines and strips empty (64-bit ids), polys the triangles (32-bit
  // ids).
  for (int empty = 0; empty < 3; ++empty)
  {
    numeric(topology, "Int64", "connectivity", 1, false, "", "", ArrayBytes{});
    numeric(topology, "Int64", "offsets", 1, false, "", "", ArrayBytes{});
  }
  const auto* ids = reinterpret_cast<const std::int64_t*>(mesh.triangles.data());
  static_assert(sizeof(mesh.triangles[0]) == 3 * sizeof(std::int64_t), "a triangle is three packed ids");
  {
    numeric(topology, "Int32", "connectivity", 1, false, "", "",
      { 3 * triangles * sizeof(std::int32_t),
        [ids](std::size_t first, std::size_t count, unsigned char* out)
        {
          const std::size_t from = first / sizeof(std::int32_t), n = count / sizeof(std::int32_t);
          auto* to = reinterpret_cast<std::int32_t*>(out);
          for (std::size_t i = 0; i < n; ++i)
            to[i] = static_cast<std::int32_t>(ids[from + i]);
        } });
    numeric(topology, "Int32", "offsets", 1, false, "", "",
      { triangles * sizeof(std::int32_t),
        [](std::size_t first, std::size_t count, unsigned char* out)
        {
          const std::size_t from = first / sizeof(std::int32_t), n = count / sizeof(std::int32_t);
          auto* to = reinterpret_cast<std::int32_t*>(out);
          for (std::size_t i = 0; i < n; ++i)
            to[i] = static_cast<std::int32_t>(3 * (from + i + 1));
        } });
  }

  // The XML (each array's offset into the appended data padded to a width
  // of its own: the XML is as long whatever the offsets), the data after it
  // an array at a time, then the XML again with the offsets.
  auto header = [&]
  {
    std::size_t offset = 0;
    auto lines = [&](std::string& xml, const std::vector<ArrayEntry>& entries, std::size_t first, std::size_t last, const char* indent)
    {
      for (std::size_t k = first; k < last; ++k)
      {
        xml += indent + entries[k].element + padded("offset", std::to_string(offset)) + "/>\n";
        offset += entries[k].appendedSize;
      }
    };
    std::string xml = "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\" header_type=\"UInt32\" "
                      "compressor=\"vtkLZ4DataCompressor\">\n  <PolyData>\n    <FieldData>\n";
    lines(xml, field, 0, field.size(), "      ");
    xml += "    </FieldData>\n    <Piece " + padded("NumberOfPoints", std::to_string(points)) + " " +
      padded("NumberOfVerts", "0") + " " + padded("NumberOfLines", "0") + " " + padded("NumberOfStrips", "0") + " " +
      padded("NumberOfPolys", std::to_string(triangles)) + ">\n      <PointData>\n      </PointData>\n      <CellData>\n";
    lines(xml, cells, 0, cells.size(), "        ");
    xml += "      </CellData>\n      <Points>\n";
    lines(xml, pointArrays, 0, pointArrays.size(), "        ");
    xml += "      </Points>\n";
    const char* groups[4] = { "Verts", "Lines", "Strips", "Polys" };
    for (std::size_t g = 0; g < 4; ++g)
    {
      xml += std::string("      <") + groups[g] + ">\n";
      lines(xml, topology, 2 * g, 2 * g + 2, "        ");
      xml += std::string("      </") + groups[g] + ">\n";
    }
    xml += "    </Piece>\n  </PolyData>\n  <AppendedData encoding=\"raw\">\n   _";
    return xml;
  };

  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  const std::string placeholder = header();
  out.write(placeholder.data(), static_cast<std::streamsize>(placeholder.size()));
  // (The writer's buffers kept from rock to rock: one rock's largest array
  // in memory, its pages touched once.)
  thread_local std::vector<unsigned char> raw, packed, bytes;
  for (auto* entries : { &field, &cells, &pointArrays, &topology })
    for (ArrayEntry& e : *entries)
    {
      appended(e.data, *compressor, raw, packed, bytes, file);
      e.appendedSize = bytes.size();
      out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    }
  const std::string end = "\n  </AppendedData>\n</VTKFile>\n";
  out.write(end.data(), static_cast<std::streamsize>(end.size()));
  const std::string xml = header();
  if (xml.size() != placeholder.size())
    throw std::logic_error(file.string() + ": an offset wider than its place in the XML");
  out.seekp(0);
  out.write(xml.data(), static_cast<std::streamsize>(xml.size()));
  out.close();
  if (!out)
    throw std::runtime_error(file.string() + ": cannot be written");
  return true;
}
}
