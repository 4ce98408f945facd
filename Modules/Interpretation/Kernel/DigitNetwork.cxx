#include "DigitNetwork.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace geosketch
{
namespace
{
constexpr char Magic[8] = { 'G', 'S', 'D', 'I', 'G', 'N', 'E', 'T' };
constexpr std::uint32_t Version = 1;
constexpr int Pool1 = DigitNetwork::Side1 / 2, Pool2 = DigitNetwork::Side2 / 2;
constexpr double DigitBox = 20.0, DigitPen = 2.5; // the reader's pen: 5 px at an ink height of 40
}

DigitInput digitInput(const std::vector<Polyline2>& strokes)
{
  DigitInput input{};
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  for (const Polyline2& stroke : strokes)
    for (const Point2& p : stroke)
      if (std::isfinite(p.x()) && std::isfinite(p.y()))
      {
        xmin = std::min(xmin, p.x());
        xmax = std::max(xmax, p.x());
        ymin = std::min(ymin, p.y());
        ymax = std::max(ymax, p.y());
      }
  if (!(xmin <= xmax))
    return input;
  // renderAngleImage scales the height: a digit wider than tall is drawn
  // lower, so that its width is the box's.
  const double w = xmax - xmin, h = ymax - ymin;
  const double inkHeight = w > h ? std::max(DigitPen + 1.0, DigitPen + (DigitBox - DigitPen) * h / w) : DigitBox;
  AnglePen pen;
  pen.inkHeight = inkHeight;
  pen.width = DigitPen;
  pen.padding = 0;
  const GrayImage image = renderAngleImage(strokes, pen);
  const int left = (DigitNetwork::Side - image.width) / 2, top = (DigitNetwork::Side - image.height) / 2;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
    {
      const int X = left + x, Y = top + y;
      if (X >= 0 && X < DigitNetwork::Side && Y >= 0 && Y < DigitNetwork::Side)
        input[static_cast<std::size_t>(Y * DigitNetwork::Side + X)] = (255.0f - image.at(x, y)) / 255.0f;
    }
  return input;
}

std::array<std::vector<float>*, 8> DigitNetwork::Parameters::vectors()
{
  return { &w1, &b1, &w2, &b2, &w3, &b3, &w4, &b4 };
}

std::array<const std::vector<float>*, 8> DigitNetwork::Parameters::vectors() const
{
  return { &w1, &b1, &w2, &b2, &w3, &b3, &w4, &b4 };
}

std::size_t DigitNetwork::Parameters::size() const
{
  std::size_t n = 0;
  for (const std::vector<float>* v : vectors())
    n += v->size();
  return n;
}

float* DigitNetwork::Parameters::at(std::size_t i)
{
  for (std::vector<float>* v : vectors())
  {
    if (i < v->size())
      return v->data() + i;
    i -= v->size();
  }
  return nullptr;
}

void DigitNetwork::Parameters::scaleAdd(const Parameters& other, float factor)
{
  const auto theirs = other.vectors();
  const auto mine = vectors();
  for (std::size_t k = 0; k < mine.size(); ++k)
    for (std::size_t i = 0; i < mine[k]->size(); ++i)
      (*mine[k])[i] += factor * (*theirs[k])[i];
}

void DigitNetwork::Parameters::zero()
{
  for (std::vector<float>* v : vectors())
    std::fill(v->begin(), v->end(), 0.0f);
}

DigitNetwork DigitNetwork::zeros()
{
  DigitNetwork n;
  n.P.w1.assign(Maps1 * Kernel * Kernel, 0.0f);
  n.P.b1.assign(Maps1, 0.0f);
  n.P.w2.assign(Maps2 * Maps1 * Kernel * Kernel, 0.0f);
  n.P.b2.assign(Maps2, 0.0f);
  n.P.w3.assign(Hidden * Flat, 0.0f);
  n.P.b3.assign(Hidden, 0.0f);
  n.P.w4.assign(Classes * Hidden, 0.0f);
  n.P.b4.assign(Classes, 0.0f);
  return n;
}

DigitNetwork DigitNetwork::random(std::mt19937& random)
{
  DigitNetwork n = zeros();
  auto fill = [&random](std::vector<float>& v, int fanIn)
  {
    std::normal_distribution<float> normal(0.0f, std::sqrt(2.0f / static_cast<float>(fanIn)));
    for (float& x : v)
      x = normal(random);
  };
  fill(n.P.w1, Kernel * Kernel);
  fill(n.P.w2, Maps1 * Kernel * Kernel);
  fill(n.P.w3, Flat);
  fill(n.P.w4, Hidden);
  return n;
}

std::vector<DigitNetwork> DigitNetwork::read(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::runtime_error("the digits network " + path + " cannot be opened");
  char magic[8];
  std::uint32_t version = 0, networks = 0, count = 0;
  in.read(magic, 8);
  in.read(reinterpret_cast<char*>(&version), 4);
  in.read(reinterpret_cast<char*>(&networks), 4);
  in.read(reinterpret_cast<char*>(&count), 4);
  if (!in || std::memcmp(magic, Magic, 8) != 0 || version != Version)
    throw std::runtime_error(path + " is not a digits network (version " + std::to_string(Version) + ")");
  const std::size_t expected = zeros().P.size();
  if (count != expected)
    throw std::runtime_error(path + ": " + std::to_string(count) + " weights a network, this one has " + std::to_string(expected));
  if (networks < 1 || networks > 64)
    throw std::runtime_error(path + ": " + std::to_string(networks) + " networks (1 to 64 expected)");
  std::vector<DigitNetwork> out;
  for (std::uint32_t k = 0; k < networks; ++k)
  {
    DigitNetwork n = zeros();
    for (std::vector<float>* v : n.P.vectors())
      in.read(reinterpret_cast<char*>(v->data()), static_cast<std::streamsize>(v->size() * sizeof(float)));
    if (!in)
      throw std::runtime_error(path + " ends before the weights of its network " + std::to_string(k + 1) + " of " +
        std::to_string(networks));
    for (const std::vector<float>* v : n.P.vectors())
      if (!std::all_of(v->begin(), v->end(), [](float x) { return std::isfinite(x); }))
        throw std::runtime_error(path + ": network " + std::to_string(k + 1) + " has a weight that is not finite");
    out.push_back(std::move(n));
  }
  return out;
}

void DigitNetwork::write(const std::string& path, const std::vector<DigitNetwork>& networks)
{
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    const auto count = static_cast<std::uint32_t>(networks.empty() ? 0 : networks.front().P.size());
    const auto many = static_cast<std::uint32_t>(networks.size());
    out.write(Magic, 8);
    out.write(reinterpret_cast<const char*>(&Version), 4);
    out.write(reinterpret_cast<const char*>(&many), 4);
    out.write(reinterpret_cast<const char*>(&count), 4);
    for (const DigitNetwork& n : networks)
      for (const std::vector<float>* v : n.P.vectors())
        out.write(reinterpret_cast<const char*>(v->data()), static_cast<std::streamsize>(v->size() * sizeof(float)));
    out.close();
    if (!out)
      throw std::runtime_error("cannot write " + temporary);
  }
  std::filesystem::rename(temporary, path);
}

struct DigitNetwork::Activations
{
  std::array<float, Maps1 * Side1 * Side1> a1;
  std::array<float, Maps1 * Pool1 * Pool1> p1;
  std::array<int, Maps1 * Pool1 * Pool1> arg1;
  std::array<float, Maps2 * Side2 * Side2> a2;
  std::array<float, Flat> p2;
  std::array<int, Flat> arg2;
  std::array<float, Hidden> h;
  std::array<float, Classes> p;
};

namespace
{
/// 2 x 2 max-pooling of `maps` maps of side `side`; where each maximum was.
template <std::size_t In, std::size_t Out>
void pool(const std::array<float, In>& in, int maps, int side, std::array<float, Out>& out, std::array<int, Out>& arg)
{
  const int half = side / 2;
  for (int m = 0; m < maps; ++m)
    for (int y = 0; y < half; ++y)
      for (int x = 0; x < half; ++x)
      {
        int best = (m * side + 2 * y) * side + 2 * x;
        for (int dy = 0; dy < 2; ++dy)
          for (int dx = 0; dx < 2; ++dx)
          {
            const int i = (m * side + 2 * y + dy) * side + 2 * x + dx;
            if (in[static_cast<std::size_t>(i)] > in[static_cast<std::size_t>(best)])
              best = i;
          }
        const auto o = static_cast<std::size_t>((m * half + y) * half + x);
        out[o] = in[static_cast<std::size_t>(best)];
        arg[o] = best;
      }
}
}

void DigitNetwork::forward(const DigitInput& in, Activations& a) const
{
  // Convolution 1 (valid), ReLU.
  for (int m = 0; m < Maps1; ++m)
  {
    const float* w = P.w1.data() + m * Kernel * Kernel;
    for (int y = 0; y < Side1; ++y)
      for (int x = 0; x < Side1; ++x)
      {
        float s = P.b1[static_cast<std::size_t>(m)];
        for (int ky = 0; ky < Kernel; ++ky)
          for (int kx = 0; kx < Kernel; ++kx)
            s += w[ky * Kernel + kx] * in[static_cast<std::size_t>((y + ky) * Side + x + kx)];
        a.a1[static_cast<std::size_t>((m * Side1 + y) * Side1 + x)] = std::max(s, 0.0f);
      }
  }
  pool(a.a1, Maps1, Side1, a.p1, a.arg1);
  // Convolution 2 over all of the first maps, ReLU.
  for (int m = 0; m < Maps2; ++m)
    for (int y = 0; y < Side2; ++y)
      for (int x = 0; x < Side2; ++x)
      {
        float s = P.b2[static_cast<std::size_t>(m)];
        for (int c = 0; c < Maps1; ++c)
        {
          const float* w = P.w2.data() + (m * Maps1 + c) * Kernel * Kernel;
          const float* p = a.p1.data() + c * Pool1 * Pool1;
          for (int ky = 0; ky < Kernel; ++ky)
            for (int kx = 0; kx < Kernel; ++kx)
              s += w[ky * Kernel + kx] * p[(y + ky) * Pool1 + x + kx];
        }
        a.a2[static_cast<std::size_t>((m * Side2 + y) * Side2 + x)] = std::max(s, 0.0f);
      }
  pool(a.a2, Maps2, Side2, a.p2, a.arg2);
  for (int j = 0; j < Hidden; ++j)
  {
    float s = P.b3[static_cast<std::size_t>(j)];
    const float* w = P.w3.data() + j * Flat;
    for (int i = 0; i < Flat; ++i)
      s += w[i] * a.p2[static_cast<std::size_t>(i)];
    a.h[static_cast<std::size_t>(j)] = std::max(s, 0.0f);
  }
  float top = -std::numeric_limits<float>::infinity();
  for (int k = 0; k < Classes; ++k)
  {
    float s = P.b4[static_cast<std::size_t>(k)];
    const float* w = P.w4.data() + k * Hidden;
    for (int j = 0; j < Hidden; ++j)
      s += w[j] * a.h[static_cast<std::size_t>(j)];
    a.p[static_cast<std::size_t>(k)] = s;
    top = std::max(top, s);
  }
  float sum = 0;
  for (float& z : a.p)
    sum += (z = std::exp(z - top));
  for (float& z : a.p)
    z /= sum;
}

std::array<float, DigitNetwork::Classes> DigitNetwork::classify(const DigitInput& input) const
{
  Activations a;
  forward(input, a);
  return a.p;
}

float DigitNetwork::addGradient(const DigitInput& in, int label, Parameters& g) const
{
  Activations a;
  forward(in, a);
  std::array<float, Classes> dz;
  for (int k = 0; k < Classes; ++k)
    dz[static_cast<std::size_t>(k)] = a.p[static_cast<std::size_t>(k)] - (k == label ? 1.0f : 0.0f);
  std::array<float, Hidden> dh{};
  for (int k = 0; k < Classes; ++k)
  {
    const float d = dz[static_cast<std::size_t>(k)];
    g.b4[static_cast<std::size_t>(k)] += d;
    for (int j = 0; j < Hidden; ++j)
    {
      g.w4[static_cast<std::size_t>(k * Hidden + j)] += d * a.h[static_cast<std::size_t>(j)];
      dh[static_cast<std::size_t>(j)] += P.w4[static_cast<std::size_t>(k * Hidden + j)] * d;
    }
  }
  std::array<float, Flat> dflat{};
  for (int j = 0; j < Hidden; ++j)
  {
    const float d = a.h[static_cast<std::size_t>(j)] > 0 ? dh[static_cast<std::size_t>(j)] : 0.0f;
    if (d == 0)
      continue;
    g.b3[static_cast<std::size_t>(j)] += d;
    float* gw = g.w3.data() + j * Flat;
    const float* w = P.w3.data() + j * Flat;
    for (int i = 0; i < Flat; ++i)
    {
      gw[i] += d * a.p2[static_cast<std::size_t>(i)];
      dflat[static_cast<std::size_t>(i)] += w[i] * d;
    }
  }
  std::array<float, Maps2 * Side2 * Side2> da2{};
  for (int i = 0; i < Flat; ++i)
  {
    const auto at = static_cast<std::size_t>(a.arg2[static_cast<std::size_t>(i)]);
    if (a.a2[at] > 0)
      da2[at] += dflat[static_cast<std::size_t>(i)];
  }
  std::array<float, Maps1 * Pool1 * Pool1> dp1{};
  for (int m = 0; m < Maps2; ++m)
    for (int y = 0; y < Side2; ++y)
      for (int x = 0; x < Side2; ++x)
      {
        const float d = da2[static_cast<std::size_t>((m * Side2 + y) * Side2 + x)];
        if (d == 0)
          continue;
        g.b2[static_cast<std::size_t>(m)] += d;
        for (int c = 0; c < Maps1; ++c)
        {
          const int offset = (m * Maps1 + c) * Kernel * Kernel;
          float* gw = g.w2.data() + offset;
          const float* w = P.w2.data() + offset;
          const float* p = a.p1.data() + c * Pool1 * Pool1;
          float* dp = dp1.data() + c * Pool1 * Pool1;
          for (int ky = 0; ky < Kernel; ++ky)
            for (int kx = 0; kx < Kernel; ++kx)
            {
              const int q = (y + ky) * Pool1 + x + kx;
              gw[ky * Kernel + kx] += d * p[q];
              dp[q] += w[ky * Kernel + kx] * d;
            }
        }
      }
  std::array<float, Maps1 * Side1 * Side1> da1{};
  for (std::size_t i = 0; i < dp1.size(); ++i)
  {
    const auto at = static_cast<std::size_t>(a.arg1[i]);
    if (a.a1[at] > 0)
      da1[at] += dp1[i];
  }
  for (int m = 0; m < Maps1; ++m)
  {
    float* gw = g.w1.data() + m * Kernel * Kernel;
    for (int y = 0; y < Side1; ++y)
      for (int x = 0; x < Side1; ++x)
      {
        const float d = da1[static_cast<std::size_t>((m * Side1 + y) * Side1 + x)];
        if (d == 0)
          continue;
        g.b1[static_cast<std::size_t>(m)] += d;
        for (int ky = 0; ky < Kernel; ++ky)
          for (int kx = 0; kx < Kernel; ++kx)
            gw[ky * Kernel + kx] += d * in[static_cast<std::size_t>((y + ky) * Side + x + kx)];
      }
  }
  return -std::log(std::max(a.p[static_cast<std::size_t>(label)], 1e-30f));
}
}
