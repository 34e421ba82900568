// Points that carry no label (their label is Params::unknown_label, as the points of a training
// file that no one classified): samples of the surface that vote for no label.
#pragma once

#include <climits>

namespace semcollapse {

/// The value (what the mesh follows: label, instance or both, as ranks >= 0) of an unlabeled
/// point. It weighs in C_g and in its face's occupancy, never in a vote, a label plane, a
/// division, an edge-point or label-support test.
constexpr int kUnlabeled = INT_MIN + 2;

}  // namespace semcollapse
