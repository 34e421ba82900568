// The steps of sample_faces (semcollapse/surface.hpp): Poisson-disk samples of a labeled mesh.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "semcollapse/mesh.hpp"
#include "semcollapse/surface.hpp"

namespace semcollapse {

/// Candidates drawn per sample expected: the greedy thinning keeps about one in this many.
constexpr double kOversampling = 10;
/// The default density puts this many points on a face of mean area: twice the 20 points per
/// face the SUM case is scored with, since the run's points, not the scoring ones, place the
/// label boundaries (on the SUM crop at a quarter of its faces, scored against an independent
/// cloud of 20 per face: 0.09 % wrong points when sampled at 20 per face, 0.02-0.03 % at 40-60).
constexpr double kDefaultPointsPerFace = 40;
/// The thinning goes through space in blocks this many Poisson radii wide, each in a random order.
constexpr double kBlockRadii = 32;
/// Most samples one call may make (density x area), some 80 bytes each while they are made.
constexpr double kMaxSamples = 2e7;

/// Counter-based random bits: the same (seed, stream, i), the same bits, on every platform.
std::uint64_t random_bits(std::uint64_t seed, std::uint64_t stream, std::uint64_t i);
/// A double in [0, 1) from the top 53 bits.
inline double unit_interval(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

/// Each face's area, computed around `origin`.
std::vector<double> face_areas(const Mesh& mesh, const Vec3& origin);

/// The density asked for, or for 0 the default: kDefaultPointsPerFace / the mean area of the
/// faces of non-zero area. InputError for a negative, NaN or infinite density.
double resolve_density(double density, const std::vector<double>& areas);

/// first[f] .. first[f + 1]: the candidates of face f, `total` in all, in proportion to the
/// areas (systematic sampling from a random offset `offset` in [0, 1)).
std::vector<std::uint64_t> candidates_per_face(const std::vector<double>& areas, std::uint64_t total, double offset);

}  // namespace semcollapse
