// SPDX-License-Identifier: MIT
// Robust refinement of a surveyed anchor shape: landed anchor-drones range among themselves for a
// long time (static geometry, REFERENCE §6: averaging shrinks the noise as 1/√n, leaving each
// pair's static bias), and the shape is the least-squares fit of all pair distances, started
// from classical MDS (classical_mds.hpp):
//   min Σ ρ((d_ij − ‖x_i − x_j‖) / σ_ij)     ρ: Huber (quadratic within huber_k σ, linear beyond)
// by Levenberg–Marquardt with iteratively re-weighted Huber weights. The gauge (translation and
// rotation, which no distance sees) is held by adding c·G·Gᵀ to the normal matrix, G the
// orthonormal gauge directions at the current shape, so the step has no gauge component. After
// convergence the pair with the largest normalised residual beyond reject_sigma is rejected and
// the fit repeated, while every anchor keeps enough pairs and the shape stays rigid. The result
// carries a covariance per anchor from the inverse normal matrix in the inner-constraint gauge,
// (N + c·GGᵀ)⁻¹ − GGᵀ/c = N⁺ (shape relative to its centroid and mean orientation), scaled by the
// a-posteriori variance factor when that exceeds 1.
// MDS's reflection is not observable from distances; resolve_reflection() settles it (and the
// rough orientation) by the commanded landing layout. Float, fixed sizes, no heap: the 48 × 48
// normal matrix lives in the ShapeRefiner instance (≈ 19 kB: give it static storage on the MCU).
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "core/estimation/mds/classical_mds.hpp"

namespace landloc::est {

inline constexpr int kMaxShapeParameters = 3 * kMaxMdsAnchors;

// What the anchors measured among themselves: a long average per pair and its 1σ (the averaging
// noise and the prior of the pair's static bias); a pair with std_m ≤ 0 was not measured.
struct PairSurvey {
  int n = 0;
  float distance_m[kMaxMdsAnchors][kMaxMdsAnchors] = {};
  float std_m[kMaxMdsAnchors][kMaxMdsAnchors] = {};
};

struct ShapeRefinementConfig {
  int dims = 2;                // 2: anchors on the floor (z kept from the start), 3: full 3D
  float huber_k = 1.345f;      // Huber threshold in units of σ (95 % efficiency for Gaussian noise)
  float reject_sigma = 4.0f;   // a pair whose |residual| exceeds this many σ is rejected
  int max_rejected_pairs = 8;
  int max_iterations = 40;     // LM iterations per fit
  float step_tolerance_m = 1e-4f;
};

enum class ShapeStatus : uint8_t {
  Ok = 0,
  BadInput,      // dims, n, start size, or a distance / σ not finite, negative or asymmetric
  TooFewAnchors, // fewer than dims + 1 anchors with at least dims measured pairs
  NotRigid,      // the measured pairs do not fix the shape (normal matrix singular beyond the gauge)
};
const char* to_string(ShapeStatus status);

struct ShapeResult {
  ShapeStatus status = ShapeStatus::BadInput;
  MdsCoordinates coordinates;                 // one row per anchor, in the start's frame
  Eigen::Matrix3f covariance[kMaxMdsAnchors]; // per anchor (m²); z row/column zero with dims 2
  bool surveyed[kMaxMdsAnchors] = {};         // false: too few pairs (a dead AD); row left as started
  bool pair_rejected[kMaxMdsAnchors][kMaxMdsAnchors] = {};
  int rejected_pairs = 0;
  int used_pairs = 0;
  int iterations = 0;                         // LM iterations over all fits
  float rms_normalized_residual = 0.0f;       // RMS of residual / σ over the used pairs
};

class ShapeRefiner {
 public:
  // The whole refinement: begin, iterate to convergence, reject, repeat, finish.
  ShapeResult refine(const PairSurvey& pairs, const MdsCoordinates& start, const ShapeRefinementConfig& config);
  // The same into `out` (no 1 kB result on the caller's stack: the MCU's).
  void refine(const PairSurvey& pairs, const MdsCoordinates& start, const ShapeRefinementConfig& config, ShapeResult& out);

  // The steps, for callers that spread the work over time (and for the instruction bench).
  ShapeStatus begin(const PairSurvey& pairs, const MdsCoordinates& start, const ShapeRefinementConfig& config);
  bool iterate();        // one LM iteration; false once converged (step below tolerance or no decrease)
  ShapeResult finish();  // covariance and result of the current shape
  void finish(ShapeResult& out);

 private:
  using Square = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxShapeParameters, kMaxShapeParameters>;
  using Vector = Eigen::Matrix<float, Eigen::Dynamic, 1, 0, kMaxShapeParameters, 1>;
  using Gauge = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxShapeParameters, 6>;

  bool used(int i, int j) const;
  void update_active();
  float cost_of(const MdsCoordinates& x) const;
  void build_normal(bool robust_weights);
  float build_gauge();
  bool factor();
  void solve(Vector& b) const;
  int fit();                       // iterate to convergence; returns iterations
  bool rigid();                    // the normal matrix at the current shape is regular beyond the gauge
  int worst_pair(int* a, int* b) const;

  PairSurvey pairs_;
  ShapeRefinementConfig config_;
  MdsCoordinates x_;
  bool active_[kMaxMdsAnchors] = {};
  bool rejected_[kMaxMdsAnchors][kMaxMdsAnchors] = {};
  int rejected_count_ = 0;
  int iterations_ = 0;
  float mu_ = 1e-3f;
  float cost_ = 0.0f;
  Square normal_, factor_;
  Vector gradient_;
  Gauge gauge_;
};

// ‖x_i − x_j‖ over the first dims coordinates.
float pair_distance(const MdsCoordinates& x, int i, int j, int dims);

// Rotates, translates and (if the mirror image fits better) reflects a refined shape onto the
// commanded landing layout (the ADs' targets, same order), covariances included: the MDS
// reflection is resolved and the shape carries the commanded orientation. Only surveyed anchors
// are used. Returns false when fewer than dims of them remain or they are degenerate.
bool resolve_reflection(ShapeResult& shape, const MdsCoordinates& commanded, int dims);
// The same with the alignment's points in `scratch` (kMaxMdsAnchors of them; 1.1 kB off the stack).
struct AlignmentPoint;
bool resolve_reflection(ShapeResult& shape, const MdsCoordinates& commanded, int dims, AlignmentPoint* scratch);

}  // namespace landloc::est
