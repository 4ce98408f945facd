#include "DigitCorpus.h"

#include <leptonica/allheaders.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <memory>
#include <numeric>
#include <set>
#include <stdexcept>
#include <utility>

namespace geosketch::angles
{
namespace
{
constexpr int N = kDigitSize;
constexpr int kPixels = N * N;

// Zhang-Suen thinning of a binary image (1 ink), with a one-pixel border of 0.
void thin(std::vector<int>& b, int w, int h)
{
  auto at = [&](int x, int y) { return (x < 0 || y < 0 || x >= w || y >= h) ? 0 : b[y * w + x]; };
  bool changed = true;
  while (changed)
  {
    changed = false;
    for (int pass = 0; pass < 2; ++pass)
    {
      std::vector<int> remove;
      for (int y = 0; y < h; ++y)
      {
        for (int x = 0; x < w; ++x)
        {
          if (!at(x, y))
          {
            continue;
          }
          const int p[8] = { at(x, y - 1), at(x + 1, y - 1), at(x + 1, y), at(x + 1, y + 1), at(x, y + 1),
            at(x - 1, y + 1), at(x - 1, y), at(x - 1, y - 1) };
          const int count = std::accumulate(p, p + 8, 0);
          int transitions = 0;
          for (int i = 0; i < 8; ++i)
          {
            transitions += (p[i] == 0 && p[(i + 1) % 8] == 1);
          }
          if (count < 2 || count > 6 || transitions != 1)
          {
            continue;
          }
          const bool ok = pass == 0 ? (p[0] * p[2] * p[4] == 0 && p[2] * p[4] * p[6] == 0)
                                    : (p[0] * p[2] * p[6] == 0 && p[0] * p[4] * p[6] == 0);
          if (ok)
          {
            remove.push_back(y * w + x);
          }
        }
      }
      for (int i : remove)
      {
        b[i] = 0;
      }
      changed = changed || !remove.empty();
    }
  }
}

std::vector<Polyline2> smooth(std::vector<Polyline2> lines)
{
  for (Polyline2& line : lines)
  {
    const bool closed = line.size() > 3 && (line.front() - line.back()).norm() < 1e-9;
    for (int round = 0; round < 2 && line.size() >= 3; ++round)
    {
      Polyline2 s = line;
      for (size_t i = 1; i + 1 < line.size(); ++i)
      {
        s[i] = 0.25 * line[i - 1] + 0.5 * line[i] + 0.25 * line[i + 1];
      }
      if (closed)
      {
        s.front() = s.back() = 0.25 * line[line.size() - 2] + 0.5 * line[0] + 0.25 * line[1];
      }
      line = std::move(s);
    }
  }
  return lines;
}
}

DigitSamples readDigitSamples(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    throw std::runtime_error(path + ": cannot be opened");
  }
  char magic[8];
  in.read(magic, 8);
  if (!in || std::string(magic, 8) != "GSDIGITS")
  {
    throw std::runtime_error(path + ": not a digits file (no GSDIGITS header)");
  }
  DigitSamples samples;
  for (int d = 0; d < 10; ++d)
  {
    unsigned char c[4];
    in.read(reinterpret_cast<char*>(c), 4);
    const uint32_t count = c[0] | (c[1] << 8) | (c[2] << 16) | (static_cast<uint32_t>(c[3]) << 24);
    if (!in || count > 100000)
    {
      throw std::runtime_error(path + ": bad count for digit " + std::to_string(d));
    }
    samples[d].assign(count, DigitBitmap(kPixels));
    for (DigitBitmap& bitmap : samples[d])
    {
      in.read(reinterpret_cast<char*>(bitmap.data()), kPixels);
    }
    if (!in)
    {
      throw std::runtime_error(path + ": truncated in digit " + std::to_string(d));
    }
  }
  return samples;
}

DigitSamples readDigitAtlas(const std::string& path)
{
  std::unique_ptr<PIX, void (*)(PIX*)> pix(pixRead(path.c_str()), [](PIX* p) { pixDestroy(&p); });
  if (!pix || pixGetDepth(pix.get()) != 8 || pixGetWidth(pix.get()) != 50 * N ||
    pixGetHeight(pix.get()) != 100 * N)
  {
    throw std::runtime_error(path + ": not the 8-bit 1400 x 2800 digits atlas");
  }
  DigitSamples samples;
  for (int d = 0; d < 10; ++d)
  {
    samples[d].assign(500, DigitBitmap(kPixels));
    for (int i = 0; i < 500; ++i)
    {
      const int x0 = (i % 50) * N, y0 = (10 * d + i / 50) * N;
      for (int y = 0; y < N; ++y)
      {
        for (int x = 0; x < N; ++x)
        {
          l_uint32 v = 0;
          pixGetPixel(pix.get(), x0 + x, y0 + y, &v);
          samples[d][i][y * N + x] = static_cast<unsigned char>(255 - v);
        }
      }
    }
  }
  return samples;
}

std::vector<Polyline2> traceDigit(const DigitBitmap& bitmap)
{
  const int w = N + 2, h = N + 2;
  std::vector<int> b(w * h, 0);
  for (int y = 0; y < N; ++y)
  {
    for (int x = 0; x < N; ++x)
    {
      b[(y + 1) * w + x + 1] = bitmap[y * N + x] >= 128;
    }
  }
  thin(b, w, h);
  // The skeleton's graph: 8-neighbours, without the diagonal of a staircase
  // (two pixels that also touch through a common 4-neighbour).
  auto ink = [&](int x, int y) { return x >= 0 && y >= 0 && x < w && y < h && b[y * w + x]; };
  std::map<int, std::vector<int>> adjacent;
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      if (!ink(x, y))
      {
        continue;
      }
      std::vector<int>& list = adjacent[y * w + x];
      for (int dy = -1; dy <= 1; ++dy)
      {
        for (int dx = -1; dx <= 1; ++dx)
        {
          if ((dx == 0 && dy == 0) || !ink(x + dx, y + dy))
          {
            continue;
          }
          if (dx != 0 && dy != 0 && (ink(x + dx, y) || ink(x, y + dy)))
          {
            continue;
          }
          list.push_back((y + dy) * w + x + dx);
        }
      }
    }
  }
  auto point = [&](int i) { return Point2((i % w) - 1 + 0.5, N - ((i / w) - 1 + 0.5)); };
  std::set<std::pair<int, int>> used;
  auto edge = [](int a, int c) { return std::make_pair(std::min(a, c), std::max(a, c)); };
  std::vector<Polyline2> lines;
  auto walk = [&](int start, int next) {
    Polyline2 line{ point(start) };
    int previous = start, current = next;
    used.insert(edge(previous, current));
    while (true)
    {
      line.push_back(point(current));
      if (adjacent[current].size() != 2)
      {
        break;
      }
      int following = -1;
      for (int n : adjacent[current])
      {
        if (n != previous && !used.count(edge(current, n)))
        {
          following = n;
        }
      }
      if (following < 0)
      {
        break;
      }
      used.insert(edge(current, following));
      previous = current;
      current = following;
    }
    lines.push_back(std::move(line));
  };
  // Ends first, then junctions, then what is left (closed loops).
  for (int pass = 0; pass < 3; ++pass)
  {
    for (auto& [node, list] : adjacent)
    {
      const size_t degree = list.size();
      if ((pass == 0 && degree != 1) || (pass == 1 && degree < 3))
      {
        continue;
      }
      for (int n : list)
      {
        if (!used.count(edge(node, n)))
        {
          walk(node, n);
        }
      }
    }
  }
  for (auto& [node, list] : adjacent)
  {
    if (list.empty())
    {
      lines.push_back(Polyline2{ point(node), point(node) });
    }
  }
  // Spurs of thinning: a branch of at most two pixels from a junction to an end.
  std::vector<bool> spur(lines.size(), false);
  for (size_t i = 0; i < lines.size(); ++i)
  {
    const Polyline2& line = lines[i];
    if (lines.size() > 1 && line.size() <= 3 && (line.back() - line.front()).norm() < 2.5)
    {
      for (size_t j = 0; j < lines.size() && !spur[i]; ++j)
      {
        spur[i] = j != i && lines[j].size() > 3 &&
          std::any_of(lines[j].begin(), lines[j].end(), [&](const Point2& p) {
            return (p - line.front()).norm() < 1.5 || (p - line.back()).norm() < 1.5;
          });
      }
    }
  }
  std::vector<Polyline2> kept;
  for (size_t i = 0; i < lines.size(); ++i)
  {
    if (!spur[i])
    {
      kept.push_back(std::move(lines[i]));
    }
  }
  return smooth(std::move(kept));
}

std::vector<Polyline2> composeNumberStrokes(
  const std::vector<std::vector<Polyline2>>& digits, const Handwriting& hand)
{
  std::vector<Polyline2> strokes;
  double right = 0;
  for (size_t k = 0; k < digits.size(); ++k)
  {
    const double s = k == 0 ? 1.0 : hand.secondScale;
    const double shift = k == 0 ? 0.0 : hand.secondShift;
    double xmin = 1e9, xmax = -1e9;
    for (const Polyline2& line : digits[k])
    {
      for (const Point2& p : line)
      {
        xmin = std::min(xmin, p.x());
        xmax = std::max(xmax, p.x());
      }
    }
    if (xmin > xmax)
    {
      continue;
    }
    const double offset = k == 0 ? -xmin * s : right + hand.gap - xmin * s;
    for (const Polyline2& line : digits[k])
    {
      Polyline2 placed;
      for (const Point2& p : line)
      {
        placed.emplace_back(offset + s * p.x(), s * p.y() - shift);
      }
      strokes.push_back(std::move(placed));
    }
    right = offset + s * xmax;
  }
  const double c = std::cos(hand.rotation), sn = std::sin(hand.rotation);
  for (Polyline2& line : strokes)
  {
    for (Point2& p : line)
    {
      const Point2 q(p.x() + hand.slant * p.y(), p.y());
      p = Point2(c * q.x() - sn * q.y(), sn * q.x() + c * q.y());
    }
  }
  return strokes;
}

GrayImage composeNumberScan(const std::vector<const DigitBitmap*>& digits, int gap, int shift)
{
  std::vector<std::pair<int, int>> columns;
  int width = 0;
  for (size_t k = 0; k < digits.size(); ++k)
  {
    int x0 = N, x1 = -1;
    for (int y = 0; y < N; ++y)
    {
      for (int x = 0; x < N; ++x)
      {
        if ((*digits[k])[y * N + x] > 0)
        {
          x0 = std::min(x0, x);
          x1 = std::max(x1, x);
        }
      }
    }
    if (x1 < 0)
    {
      x0 = 0;
      x1 = 0;
    }
    columns.emplace_back(x0, x1);
    width += (x1 - x0 + 1) + (k > 0 ? gap : 0);
  }
  const int pad = 4, shiftRows = std::abs(shift);
  GrayImage image;
  image.width = width + 2 * pad;
  image.height = N + shiftRows + 2 * pad;
  image.pixels.assign(static_cast<size_t>(image.width) * image.height, 255);
  int left = pad;
  for (size_t k = 0; k < digits.size(); ++k)
  {
    const int dy = pad + (k == 0 ? (shift < 0 ? shiftRows : 0) : (shift > 0 ? shiftRows : 0));
    const auto [x0, x1] = columns[k];
    for (int y = 0; y < N; ++y)
    {
      for (int x = x0; x <= x1; ++x)
      {
        unsigned char& pixel = image.pixels[static_cast<size_t>(dy + y) * image.width + left + x - x0];
        pixel = std::min<unsigned char>(pixel, 255 - (*digits[k])[y * N + x]);
      }
    }
    left += (x1 - x0 + 1) + gap;
  }
  return image;
}

std::vector<Polyline2> distortDigit(const std::vector<Polyline2>& strokes, std::mt19937& random)
{
  auto uniform = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(random); };
  const double sx = uniform(0.85, 1.15), sy = uniform(0.9, 1.1), shear = uniform(-0.15, 0.15);
  const double angle = uniform(-0.1, 0.1), c = std::cos(angle), s = std::sin(angle);
  struct Wave
  {
    double kx, ky, phase, ax, ay;
  };
  std::vector<Wave> waves;
  for (int k = 0; k < 3; ++k)
  {
    const double length = uniform(10.0, 30.0), direction = uniform(0.0, 2 * M_PI);
    waves.push_back({ 2 * M_PI / length * std::cos(direction), 2 * M_PI / length * std::sin(direction),
      uniform(0.0, 2 * M_PI), uniform(-0.6, 0.6), uniform(-0.6, 0.6) });
  }
  const Point2 centre(N / 2.0, N / 2.0);
  std::vector<Polyline2> out = strokes;
  for (Polyline2& line : out)
  {
    for (Point2& p : line)
    {
      Point2 q = p - centre;
      q = Point2(sx * (q.x() + shear * q.y()), sy * q.y());
      q = Point2(c * q.x() - s * q.y(), s * q.x() + c * q.y());
      Point2 d(0, 0);
      for (const Wave& w : waves)
      {
        const double v = std::sin(w.kx * p.x() + w.ky * p.y() + w.phase);
        d += Point2(w.ax * v, w.ay * v);
      }
      p = centre + q + d;
    }
  }
  return out;
}

Handwriting randomHandwriting(std::mt19937& random)
{
  auto uniform = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(random); };
  Handwriting hand;
  hand.penWidth = uniform(3.0, 7.5);
  hand.gap = uniform(0.5, 9.0);
  hand.slant = uniform(-0.25, 0.35);
  hand.rotation = uniform(-0.12, 0.12);
  hand.secondScale = uniform(0.85, 1.15);
  hand.secondShift = uniform(-3.0, 3.0);
  return hand;
}

std::vector<HeldOutNumber> heldOutNumbers(const DigitSamples& atlas, int copies)
{
  std::mt19937 random(20240917);
  std::array<std::vector<int>, 10> order;
  std::array<size_t, 10> next{};
  for (int d = 0; d < 10; ++d)
  {
    order[d].resize(std::min<size_t>(500, atlas[d].size()));
    std::iota(order[d].begin(), order[d].end(), 0);
    std::shuffle(order[d].begin(), order[d].end(), random);
  }
  auto take = [&](int d) {
    const DigitBitmap* bitmap = &atlas[d][order[d][next[d] % order[d].size()]];
    ++next[d];
    return bitmap;
  };
  std::vector<HeldOutNumber> numbers;
  for (int copy = 0; copy < copies; ++copy)
  {
    for (int value = 0; value <= 90; ++value)
    {
      HeldOutNumber number;
      number.value = value;
      if (value >= 10)
      {
        number.digits.push_back(take(value / 10));
      }
      number.digits.push_back(take(value % 10));
      number.hand.gap = std::uniform_real_distribution<double>(2.0, 6.0)(random);
      number.scanGap = std::uniform_int_distribution<int>(2, 6)(random);
      numbers.push_back(std::move(number));
    }
  }
  return numbers;
}
}
