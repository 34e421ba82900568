// The one rule that labels a face (paper section 7): majority vote, minimum occupancy,
// length-weighted fill of faces too small to expect a point. Start-up, star costing,
// division and the final labels all use it.
#pragma once

#include <algorithm>
#include <climits>
#include <utility>
#include <vector>

#include "base/unlabeled.hpp"
#include "labels/density.hpp"

namespace semcollapse {

/// Label of an empty face too small to expect a point, until its neighbours
/// give it theirs; it never mislabels.
constexpr int kNoLabel = INT_MIN;
/// Label of a face with too few points for its area: all its points count as mislabeled.
constexpr int kUnknown = INT_MIN + 1;

/// Majority vote; ties go to the smallest label; kUnlabeled points do not vote. kNoLabel when
/// no label votes.
int majority_label(const int* labels, std::size_t count);

class LabelRule {
 public:
  /// A face falls short of its expected count by chance with less than this
  /// probability (Poisson) before the chance test (DensityModel::tests_chance) calls it unknown.
  static constexpr double kChance = 0.01;

  LabelRule() = default;
  LabelRule(const DensityModel& density, double min_occupancy) : density_(density), min_occupancy_(min_occupancy) {}
  /// The paper's rule with one density (points per unit area) everywhere.
  LabelRule(double density, double min_occupancy) : LabelRule(DensityModel(density), min_occupancy) {}

  /// The label of the face with corners a, b, c holding `count` points of these
  /// labels: their majority when it holds at least one and at least
  /// min_occupancy x its expected count. A face short of that is kUnknown when
  /// the shortfall means something: by the paper's rule when it expects at least one
  /// point, by the chance test when so few points would come by chance with
  /// probability < kChance. Else it takes its points' majority, or kNoLabel
  /// (its neighbours decide) when it holds none. Each label stands for `weight` points
  /// (a sample of a star's points, CostedPoints) in the occupancy.
  int label(const int* labels, std::size_t count, const Vec3& a, const Vec3& b, const Vec3& c,
            double weight = 1) const;
  /// Points of a face of label `label` that carry another label (kUnlabeled ones carry none).
  static int mislabeled(const int* labels, std::size_t count, int label);
  /// The length with which the neighbour across edge p-q of the empty face a, b, c votes for
  /// its label (EmptyFaceFill), or -1 for no vote. A face the sampler does not see
  /// (DensityModel::unseen: a wall in airborne data) is the side of what stands above it, a
  /// building's wall of its roof rather than of the ground at its foot: only its edges not
  /// below its centre vote, unless `relaxed`.
  double fill_length(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p, const Vec3& q, bool relaxed) const;
  const DensityModel& density() const { return density_; }

 private:
  bool significant_shortfall(std::size_t count, double expected) const;

  DensityModel density_;
  double min_occupancy_ = 0;  ///< share of the expected count below which a face may be unknown
};

/// Votes, weighted by shared edge length, for the label of a kNoLabel face;
/// only real labels vote (not kNoLabel or kUnknown).
class LengthVote {
 public:
  void clear() { votes_.clear(); }
  void add(int label, double length);
  bool empty() const { return votes_.empty(); }
  /// The label with the most length; ties go to the smallest label.
  int winner() const;

 private:
  std::vector<std::pair<int, double>> votes_;  // a handful of labels: a vector beats a map
};

/// Gives each kNoLabel face the label sharing most edge length with it, in
/// rounds, each from the labels known at its start (so the face order does not
/// matter), through chains of such faces, until a round fills none. The votes
/// are LabelRule::fill_length's; a round that fills none is tried once more
/// relaxed, before the fill stops.
class EmptyFaceFill {
 public:
  /// `labels[f]` for faces 0..n-1; `vote(f, v, relaxed)` adds to v the label of each
  /// of face f's neighbours with fill_length(..., relaxed) where that is not -1.
  template <class Vote>
  void run(std::vector<int>& labels, Vote&& vote) {
    waiting_.clear();
    for (std::size_t f = 0; f < labels.size(); ++f)
      if (labels[f] == kNoLabel) waiting_.push_back(static_cast<int>(f));
    for (bool relaxed = false;;) {
      filled_.clear();
      for (int f : waiting_) {
        vote_.clear();
        vote(f, vote_, relaxed);
        if (!vote_.empty()) filled_.emplace_back(f, vote_.winner());
      }
      for (const auto& [f, label] : filled_) labels[f] = label;
      waiting_.erase(std::remove_if(waiting_.begin(), waiting_.end(), [&](int f) { return labels[f] != kNoLabel; }),
                     waiting_.end());
      if (!filled_.empty())
        relaxed = false;
      else if (relaxed || waiting_.empty())
        break;
      else
        relaxed = true;
    }
  }

 private:
  std::vector<int> waiting_;
  std::vector<std::pair<int, int>> filled_;
  LengthVote vote_;
};

}  // namespace semcollapse
