// Trains the angle reader's second opinion (DigitNetwork.h) on MNIST digits
// traced into pen strokes (Scripts/angle-model runs it):
//
//   TrainDigitNetwork SAMPLES.bin OUT.network [EPOCHS [SEED [NETWORKS]]]
//
// SAMPLES.bin is the training script's file of MNIST digits (DigitCorpus.h).
// Samples 0-499 of each digit are held out (the kernel test's) and never
// read here; 500-579 are the validation split, 580 and up are trained on.
// Each digit is traced once; every epoch draws each training digit anew
// under a random smooth distortion, slant and rotation (DigitCorpus's
// distortDigit, the handwriting's range), renders it as the reader does
// (digitInput) and takes a step of stochastic gradient descent with
// momentum per batch of 32, the two halves of a batch on two threads, the
// rate falling to nearly 0 along a half cosine; each network is kept as its
// last epoch left it (the validation digits are only counted, so that they
// stay a fair measure of the choices made on them).
// NETWORKS networks (default 5) are trained so, from seeds SEED, SEED + 1,
// ..., and written together: the reader takes the mean of their opinions.
#include "DigitCorpus.h"
#include "DigitNetwork.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

using namespace geosketch;
using namespace geosketch::angles;

namespace
{
struct Example
{
  std::vector<Polyline2> strokes;
  int label = 0;
};

std::vector<Polyline2> slanted(std::vector<Polyline2> strokes, double slant, double rotation)
{
  const double c = std::cos(rotation), s = std::sin(rotation);
  for (Polyline2& line : strokes)
    for (Point2& p : line)
    {
      const Point2 q(p.x() + slant * p.y(), p.y());
      p = Point2(c * q.x() - s * q.y(), s * q.x() + c * q.y());
    }
  return strokes;
}

int argmax(const std::array<float, 10>& p)
{
  return static_cast<int>(std::max_element(p.begin(), p.end()) - p.begin());
}

DigitNetwork trainOne(const std::vector<Example>& training, const std::vector<Example>& validation,
  const std::vector<DigitInput>& validationInputs, int epochs, unsigned seed)
{
  std::mt19937 random(seed);
  DigitNetwork network = DigitNetwork::random(random);
  DigitNetwork::Parameters velocity = network.parameters();
  velocity.zero();
  const int batch = 32;
  const float momentum = 0.9f, decay = 5e-4f;
  int lastRead = 0;
  std::vector<std::size_t> order(training.size());
  std::iota(order.begin(), order.end(), 0);
  for (int epoch = 0; epoch < epochs; ++epoch)
  {
    // The rate falls along a half cosine from 0.02 to nearly 0.
    const float rate = 0.01f * (1.0f + std::cos(static_cast<float>(M_PI) * epoch / epochs));
    std::shuffle(order.begin(), order.end(), random);
    std::vector<DigitInput> inputs(training.size());
    std::uniform_real_distribution<double> slant(-0.25, 0.35), rotation(-0.15, 0.15), unit(0.0, 1.0);
    for (std::size_t k = 0; k < order.size(); ++k)
    {
      const Example& e = training[order[k]];
      std::vector<Polyline2> strokes = unit(random) < 0.85 ? distortDigit(e.strokes, random) : e.strokes;
      inputs[k] = digitInput(slanted(std::move(strokes), slant(random), rotation(random)));
    }
    double loss = 0;
    for (std::size_t start = 0; start < order.size(); start += batch)
    {
      const std::size_t end = std::min(order.size(), start + batch), middle = (start + end) / 2;
      DigitNetwork::Parameters g0 = network.parameters(), g1 = network.parameters();
      g0.zero();
      g1.zero();
      double l0 = 0, l1 = 0;
      std::thread other([&]() {
        for (std::size_t k = middle; k < end; ++k)
          l1 += network.addGradient(inputs[k], training[order[k]].label, g1);
      });
      for (std::size_t k = start; k < middle; ++k)
        l0 += network.addGradient(inputs[k], training[order[k]].label, g0);
      other.join();
      loss += l0 + l1;
      g0.scaleAdd(g1, 1.0f);
      const float scale = 1.0f / static_cast<float>(end - start);
      DigitNetwork::Parameters& p = network.parameters();
      // velocity = momentum * velocity - rate * (gradient + decay * weights)
      const auto vs = velocity.vectors(), gs = g0.vectors(), ps = p.vectors();
      for (std::size_t k = 0; k < vs.size(); ++k)
        for (std::size_t i = 0; i < vs[k]->size(); ++i)
        {
          float& v = (*vs[k])[i];
          v = momentum * v - rate * (scale * (*gs[k])[i] + decay * (*ps[k])[i]);
        }
      p.scaleAdd(velocity, 1.0f);
    }
    int read = 0;
    for (std::size_t k = 0; k < validation.size(); ++k)
      read += argmax(network.classify(validationInputs[k])) == validation[k].label ? 1 : 0;
    std::printf("epoch %d rate %.4f loss %.4f validation %d / %zu (%.2f%%)\n", epoch + 1, rate,
      loss / static_cast<double>(order.size()), read, validation.size(), 100.0 * read / validation.size());
    std::fflush(stdout);
    lastRead = read;
  }
  std::printf("network of seed %u: %d of %zu validation digits read\n", seed, lastRead, validation.size());
  return network;
}
}

int main(int argc, char** argv)
{
  if (argc < 3)
  {
    std::fprintf(stderr, "usage: %s SAMPLES.bin OUT.network [EPOCHS [SEED]]\n", argv[0]);
    return 2;
  }
  try
  {
    const int epochs = argc > 3 ? std::stoi(argv[3]) : 40;
    const unsigned seed = argc > 4 ? static_cast<unsigned>(std::stoul(argv[4])) : 1u;
    const int networks = argc > 5 ? std::max(1, std::stoi(argv[5])) : 5;
    const DigitSamples samples = readDigitSamples(argv[1]);
    std::vector<Example> training, validation;
    for (int d = 0; d < 10; ++d)
      for (std::size_t i = 500; i < samples[static_cast<std::size_t>(d)].size(); ++i)
        (i < 580 ? validation : training).push_back({ traceDigit(samples[static_cast<std::size_t>(d)][i]), d });
    std::printf("%zu training digits, %zu validation digits\n", training.size(), validation.size());
    std::vector<DigitInput> validationInputs;
    for (const Example& e : validation)
      validationInputs.push_back(digitInput(e.strokes));

    std::vector<DigitNetwork> ensemble;
    for (int k = 0; k < networks; ++k)
      ensemble.push_back(trainOne(training, validation, validationInputs, epochs, seed + static_cast<unsigned>(k)));
    int read = 0;
    for (std::size_t i = 0; i < validation.size(); ++i)
    {
      std::array<float, 10> p{};
      for (const DigitNetwork& n : ensemble)
      {
        const std::array<float, 10> q = n.classify(validationInputs[i]);
        for (int d = 0; d < 10; ++d)
          p[static_cast<std::size_t>(d)] += q[static_cast<std::size_t>(d)];
      }
      read += argmax(p) == validation[i].label ? 1 : 0;
    }
    DigitNetwork::write(argv[2], ensemble);
    std::printf("wrote %s: %d networks, together %d of %zu validation digits read (%.2f%%)\n", argv[2], networks, read,
      validation.size(), 100.0 * read / validation.size());
    return 0;
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "TrainDigitNetwork: %s\n", e.what());
    return 1;
  }
}
