// Where in a pixel the camera rays go: the supersampling pattern.
#pragma once

#include <vector>

#include "core/math.h"

namespace strahl {

/// Sample positions inside the unit pixel [0,1)², deterministic for a given count.
/// A perfect square n = k² gives the centres of a k×k grid of equal cells (stratified, no
/// jitter: renders are reproducible). Any other n gives a golden-ratio (Fibonacci) lattice: one
/// sample in each of n columns, at heights spaced by the golden ratio, which spreads any number
/// of points evenly. Every pattern's mean is the pixel centre.
std::vector<Vec2> pixel_samples(int count);

}  // namespace strahl
