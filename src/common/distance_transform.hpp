#pragma once
// The one-dimensional squared Euclidean distance transform (Felzenszwalb & Huttenlocher,
// "Distance Transforms of Sampled Functions", 2012): the lower envelope of the parabolas rooted at
// the sites, in linear time. Two passes of it (columns, then rows) give the exact 2-D transform;
// planning::ObstacleDistanceGrid and slam::ObstacleDistanceField are built on it.

namespace botlab {

/// d[q] = min over sites p of (q - p)^2 + f[p], for q in [0, n). A site is a finite f[p]; +inf
/// marks "no site" (every d is +inf when there is none). v (n ints) and z (n + 1 doubles) are
/// scratch space supplied by the caller, so that repeated calls do not allocate.
void squared_distance_transform_1d(const double* f, int n, double* d, int* v, double* z);

}  // namespace botlab
