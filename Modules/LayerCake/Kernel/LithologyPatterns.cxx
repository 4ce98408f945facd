#include "LithologyPatterns.h"

#include "Lithology.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace geosketch
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

/// A tile being drawn: ink coverage per pixel, elements wrapped around.
struct Canvas
{
  int n;
  std::vector<float> ink;
  explicit Canvas(int size)
    : n(size)
    , ink(static_cast<std::size_t>(size) * size, 0.f)
  {
  }

  /// Coverage of a shape given by its distance function over its box (in
  /// tile pixels, y up), repeated across the tile's edges.
  template <typename Distance>
  void shape(double x0, double y0, double x1, double y1, Distance distance)
  {
    for (int oy = -1; oy <= 1; ++oy)
      for (int ox = -1; ox <= 1; ++ox)
      {
        const double dx = ox * n, dy = oy * n;
        const int i0 = std::max(0, static_cast<int>(std::floor(x0 + dx - 1)));
        const int i1 = std::min(n - 1, static_cast<int>(std::ceil(x1 + dx + 1)));
        const int j0 = std::max(0, static_cast<int>(std::floor(y0 + dy - 1)));
        const int j1 = std::min(n - 1, static_cast<int>(std::ceil(y1 + dy + 1)));
        for (int j = j0; j <= j1; ++j)
          for (int i = i0; i <= i1; ++i)
          {
            const double d = distance(i + 0.5 - dx, j + 0.5 - dy);
            const float c = static_cast<float>(std::clamp(0.5 - d, 0.0, 1.0));
            float& v = ink[static_cast<std::size_t>(j) * n + i];
            v = std::max(v, c);
          }
      }
  }

  void line(double ax, double ay, double bx, double by, double width)
  {
    const double h = 0.5 * width;
    shape(std::min(ax, bx) - h, std::min(ay, by) - h, std::max(ax, bx) + h, std::max(ay, by) + h,
      [=](double x, double y) {
        const double ux = bx - ax, uy = by - ay;
        const double l2 = ux * ux + uy * uy;
        const double t = l2 > 0 ? std::clamp(((x - ax) * ux + (y - ay) * uy) / l2, 0.0, 1.0) : 0.0;
        return std::hypot(x - ax - t * ux, y - ay - t * uy) - h;
      });
  }

  void dot(double cx, double cy, double r)
  {
    shape(cx - r, cy - r, cx + r, cy + r, [=](double x, double y) { return std::hypot(x - cx, y - cy) - r; });
  }

  void ring(double cx, double cy, double r, double width)
  {
    const double h = 0.5 * width;
    shape(cx - r - h, cy - r - h, cx + r + h, cy + r + h,
      [=](double x, double y) { return std::abs(std::hypot(x - cx, y - cy) - r) - h; });
  }

  void fill() { std::fill(ink.begin(), ink.end(), 1.f); }
};

/// A small deterministic generator (the same tile on every machine).
struct Random
{
  std::uint64_t state;
  double next()
  {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  }
};

/// Points scattered over the tile: one per cell of a g x g grid, jittered.
template <typename Mark>
void scatter(Canvas& c, int g, Random& r, Mark mark)
{
  const double cell = static_cast<double>(c.n) / g;
  for (int j = 0; j < g; ++j)
    for (int i = 0; i < g; ++i)
      mark((i + 0.15 + 0.7 * r.next()) * cell, (j + 0.15 + 0.7 * r.next()) * cell, r.next(), i + j);
}

void bricks(Canvas& c, double s, double line, double joint /* slant of the joints in x per course */)
{
  const int courses = 4;
  const double course = c.n / static_cast<double>(courses);
  for (int k = 0; k < courses; ++k)
  {
    const double y = k * course;
    c.line(0, y, c.n, y, line);
    const double offset = (k % 2) * 0.5 * (c.n / 2.0);
    for (int b = 0; b < 2; ++b)
    {
      const double x = offset + b * (c.n / 2.0);
      c.line(x, y, x + joint, y + course, line);
    }
  }
  (void)s;
}

void draw(Canvas& c, const std::string& name, Random& r)
{
  const double n = c.n, s = n / 128.0; // drawn for 128 pixels, scaled
  const double w = 2.0 * s;             // line width
  if (name == "sandstone")
    scatter(c, 9, r, [&](double x, double y, double, int) { c.dot(x, y, 1.5 * s); });
  else if (name == "siltstone")
  {
    for (int row = 0; row < 8; ++row)
    {
      const double y = (row + 0.5) * n / 8, shift = (row % 2) * n / 4;
      for (int k = 0; k < 2; ++k)
      {
        const double x = shift + k * n / 2;
        c.line(x, y, x + 26 * s, y, w);
        for (int d = 0; d < 3; ++d)
          c.dot(x + (36 + 10 * d) * s, y, 1.6 * s);
      }
    }
  }
  else if (name == "shale")
  {
    for (int row = 0; row < 10; ++row)
    {
      const double y = (row + 0.5) * n / 10, shift = (row % 2) * n / 8;
      for (int k = 0; k < 4; ++k)
        c.line(shift + k * n / 4, y, shift + k * n / 4 + 18 * s, y, w);
    }
  }
  else if (name == "mudstone")
  {
    for (int row = 0; row < 8; ++row)
      c.line(-1, (row + 0.5) * n / 8, n + 1, (row + 0.5) * n / 8, w);
  }
  else if (name == "limestone")
    bricks(c, s, w, 0.0);
  else if (name == "dolomite")
    bricks(c, s, w, 12 * s);
  else if (name == "chalk")
  {
    bricks(c, s, w, 0.0);
    for (int k = 0; k < 4; ++k)
      for (int b = 0; b < 2; ++b)
        c.dot((k % 2) * n / 4 + b * n / 2 + n / 4 + 0.0 * s, (k + 0.5) * n / 4, 1.8 * s);
  }
  else if (name == "conglomerate")
    scatter(c, 4, r, [&](double x, double y, double u, int) { c.ring(x, y, (5 + 6 * u) * s, 1.6 * s); });
  else if (name == "breccia")
    scatter(c, 4, r, [&](double x, double y, double u, int) {
      const double size = (7 + 5 * u) * s, turn = 2 * Pi * r.next();
      double px[3], py[3];
      for (int k = 0; k < 3; ++k)
      {
        px[k] = x + size * std::cos(turn + 2 * Pi * k / 3);
        py[k] = y + size * std::sin(turn + 2 * Pi * k / 3);
      }
      for (int k = 0; k < 3; ++k)
        c.line(px[k], py[k], px[(k + 1) % 3], py[(k + 1) % 3], 1.6 * s);
    });
  else if (name == "salt")
  {
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 8; ++i)
      {
        const double x = (i + 0.5) * n / 8, y = (j + 0.5) * n / 8, a = 4 * s;
        c.line(x - a, y, x + a, y, 1.5 * s);
        c.line(x, y - a, x, y + a, 1.5 * s);
      }
  }
  else if (name == "coal")
    c.fill();
  else if (name == "granite")
    scatter(c, 6, r, [&](double x, double y, double, int k) {
      const double a = 4 * s;
      if (k % 2 == 0)
      {
        c.line(x - a, y, x + a, y, 1.6 * s);
        c.line(x, y - a, x, y + a, 1.6 * s);
      }
      else
      {
        c.line(x - a, y - a, x + a, y + a, 1.6 * s);
        c.line(x - a, y + a, x + a, y - a, 1.6 * s);
      }
    });
  else if (name == "basalt")
    scatter(c, 6, r, [&](double x, double y, double, int) {
      const double a = 4.5 * s;
      c.line(x - a, y + a, x, y - a, 1.6 * s);
      c.line(x, y - a, x + a, y + a, 1.6 * s);
    });
  else if (name == "gneiss")
  {
    for (int row = 0; row < 6; ++row)
    {
      const double y0 = (row + 0.5) * n / 6;
      const int steps = 64;
      for (int k = 0; k < steps; ++k)
      {
        auto y = [&](double x) { return y0 + 5 * s * std::sin(2 * Pi * 2 * x / n + row); };
        const double xa = n * k / steps, xb = n * (k + 1) / steps;
        c.line(xa, y(xa), xb, y(xb), w);
      }
    }
  }
}
}

PatternImage lithologyPattern(const std::string& name, const std::array<double, 3>& color, int size)
{
  if (!isLithologyName(name))
    throw std::invalid_argument("unknown lithology pattern '" + name + "'; the known ones are " + lithologyNameList());
  if (size < 16)
    throw std::invalid_argument("a pattern tile needs at least 16 pixels");
  Canvas canvas(size);
  std::uint64_t seed = 1469598103934665603ull;
  for (char ch : name)
    seed = (seed ^ static_cast<unsigned char>(ch)) * 1099511628211ull;
  Random random{ seed };
  draw(canvas, name, random);
  const std::array<double, 3> ink{ 0.08, 0.08, 0.08 };
  PatternImage image;
  image.size = size;
  image.rgb.resize(3 * canvas.ink.size());
  for (std::size_t i = 0; i < canvas.ink.size(); ++i)
    for (int k = 0; k < 3; ++k)
    {
      const double v = color[k] + (ink[k] - color[k]) * canvas.ink[i];
      image.rgb[3 * i + k] = static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(v, 0.0, 1.0)));
    }
  return image;
}

std::array<double, 3> defaultLayerColor(const std::string* pattern, int index)
{
  struct Tone
  {
    const char* name;
    std::array<double, 3> rgb;
  };
  static const Tone tones[] = { { "sandstone", { 0.93, 0.82, 0.55 } }, { "siltstone", { 0.85, 0.78, 0.62 } },
    { "shale", { 0.66, 0.70, 0.60 } }, { "mudstone", { 0.72, 0.65, 0.58 } },
    { "limestone", { 0.65, 0.80, 0.88 } }, { "dolomite", { 0.72, 0.78, 0.92 } },
    { "chalk", { 0.95, 0.95, 0.90 } }, { "conglomerate", { 0.90, 0.70, 0.50 } },
    { "breccia", { 0.85, 0.62, 0.52 } }, { "salt", { 0.88, 0.80, 0.92 } }, { "coal", { 0.25, 0.25, 0.25 } },
    { "granite", { 0.95, 0.65, 0.65 } }, { "basalt", { 0.55, 0.60, 0.55 } }, { "gneiss", { 0.80, 0.72, 0.80 } } };
  if (pattern)
    for (const Tone& t : tones)
      if (*pattern == t.name)
        return t.rgb;
  // Tableau 10, lightened.
  static const std::array<double, 3> palette[] = { { 0.65, 0.76, 0.87 }, { 1.0, 0.75, 0.53 }, { 0.6, 0.85, 0.6 },
    { 1.0, 0.6, 0.6 }, { 0.79, 0.7, 0.84 }, { 0.77, 0.61, 0.58 }, { 0.97, 0.71, 0.82 }, { 0.78, 0.78, 0.78 },
    { 0.86, 0.86, 0.55 }, { 0.62, 0.85, 0.9 } };
  return palette[((index % 10) + 10) % 10];
}
}
