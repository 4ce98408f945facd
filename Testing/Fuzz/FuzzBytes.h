// The fuzzer's bytes read as small numbers, front to back, for the fuzz
// targets that build their input in code (FuzzCsgTetrahedra, FuzzRockSolids)
// instead of parsing a document: every input is a valid case, so the fuzzer
// spends its time in the meshing kernel, and a mutated byte changes one
// choice. Past the end every read gives 0 (the first choice of each), so a
// short input is a simple case and any input decodes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <vector>

namespace geosketch::fuzz
{
class FuzzBytes
{
public:
  FuzzBytes(const std::uint8_t* data, std::size_t size)
    : Data(data)
    , Size(size)
  {
  }

  std::uint8_t byte() { return At < Size ? Data[At++] : 0; }
  /// lo..hi (inclusive) from one byte.
  int range(int lo, int hi) { return lo + static_cast<int>(byte() % static_cast<unsigned>(hi - lo + 1)); }
  bool flag() { return (byte() & 1) != 0; }
  /// [0, 1] in steps of 1/65535, from two bytes.
  double unit()
  {
    const unsigned hi = byte();
    return static_cast<double>((hi << 8) | byte()) / 65535.0;
  }
  /// [-1, 1].
  double signedUnit() { return 2.0 * unit() - 1.0; }
  /// One of `choices`, from one byte.
  template <typename T>
  T pick(std::initializer_list<T> choices)
  {
    return choices.begin()[byte() % choices.size()];
  }
  /// Eight bytes: a seed for Random.
  std::uint64_t seed()
  {
    std::uint64_t s = 0;
    for (int i = 0; i < 8; ++i)
      s = (s << 8) | byte();
    return s;
  }
  bool exhausted() const { return At >= Size; }

private:
  const std::uint8_t* Data;
  std::size_t Size;
  std::size_t At = 0;
};

/// SplitMix64: many values (a function's samples on every node) from one
/// seed, the same on every machine.
class Random
{
public:
  explicit Random(std::uint64_t seed)
    : State(seed)
  {
  }
  std::uint64_t next()
  {
    std::uint64_t z = (State += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  /// [0, 1).
  double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// (-1, 1).
  double signedUnit() { return 2.0 * unit() - 1.0; }

private:
  std::uint64_t State;
};
}
