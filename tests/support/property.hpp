#pragma once
// The seed and sample count of every seeded property loop, read in one place (as Ruckig's
// test/randomizer.hpp does): each loop names its own default count and seed, and
//   MORTAR_PROPERTY_SAMPLES=N   runs N samples in every property loop instead of its default;
//   MORTAR_SEED=S               seeds every property loop with S instead of its fixed seed.
// A value that is not a positive whole number fails the test that reads it (no silent fallback).
// trace() gives the words to reproduce a failing sample.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <string>

namespace mortar::testing {

namespace internal {
// The variable's value, or `fallback` when it is unset or empty.
inline std::uint64_t positive_env(const char* name, std::uint64_t fallback) {
  const char* v = std::getenv(name);
  if (v == nullptr || *v == '\0') return fallback;
  char* end = nullptr;
  const unsigned long long n = std::strtoull(v, &end, 10);
  if (*end != '\0' || n == 0 || v[0] == '-') {
    ADD_FAILURE() << name << "='" << v << "' is not a positive whole number; unset it or give one such as "
                  << fallback;
    return fallback;
  }
  return n;
}
}  // namespace internal

// Number of samples of a property loop whose default is `fallback`.
inline int property_samples(int fallback) {
  return static_cast<int>(internal::positive_env("MORTAR_PROPERTY_SAMPLES", static_cast<std::uint64_t>(fallback)));
}

// Seed of a property loop whose fixed seed is `fallback`.
inline std::uint64_t property_seed(std::uint64_t fallback) {
  return internal::positive_env("MORTAR_SEED", fallback);
}

// "seed S, sample k of N": what a failure message needs to reproduce the sample.
inline std::string trace(std::uint64_t seed, int sample, int samples) {
  return "seed " + std::to_string(seed) + ", sample " + std::to_string(sample + 1) + " of " +
         std::to_string(samples) + " (rerun with MORTAR_SEED=" + std::to_string(seed) + ")";
}

}  // namespace mortar::testing
