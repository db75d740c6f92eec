// SPDX-License-Identifier: MIT
// The survey of landed anchor-drones (issue 15, item 1): classical MDS of the pair averages as the
// start (and the commanded layout as a second start), the robust refinement (shape_refinement.hpp), and the reflection and rough orientation
// from the commanded landing layout. An anchor with fewer than dims measured pairs (a dead AD) is
// left out and the rest are still solved; a pair that was not measured between two live anchors
// takes its commanded distance for the MDS start only (the refinement uses measured pairs only).
#pragma once

#include "core/estimation/mds/shape_refinement.hpp"
#include "core/estimation/mds/weighted_procrustes.hpp"

namespace landloc::est {

struct AnchorSurvey {
  ShapeResult shape;          // refined, in the commanded layout's orientation
  MdsCoordinates mds;         // classical MDS alone, aligned the same way (for comparison)
  MdsStatus mds_status = MdsStatus::BadSize;
};

// What the survey needs beside the refiner (whose 48 × 48 normal matrix and factor are most of
// its ≈ 19 kB) and beyond its input and result: static storage on the MCU, shared by whatever
// solves one survey at a time; survey_anchors then keeps only a few hundred bytes on the stack.
struct AnchorSurveyWorkspace {
  MdsWorkspace mds;
  MdsResult mds_result;
  DistanceMatrix distances;
  MdsCoordinates start;
  ShapeResult second;  // the fit from the commanded layout
  AlignmentPoint points[kMaxMdsAnchors];  // resolve_reflection's
};

void survey_anchors(const PairSurvey& pairs, const MdsCoordinates& commanded, const ShapeRefinementConfig& config,
                    ShapeRefiner& refiner, AnchorSurveyWorkspace& work, AnchorSurvey& out);
// The same with the AnchorSurveyWorkspace on the stack (host).
AnchorSurvey survey_anchors(const PairSurvey& pairs, const MdsCoordinates& commanded, const ShapeRefinementConfig& config,
                            ShapeRefiner& refiner);

}  // namespace landloc::est
