// SPDX-License-Identifier: MIT
// The survey of landed anchor-drones (issue 15, item 1): classical MDS of the pair averages as the
// start (and the commanded layout as a second start), the robust refinement (shape_refinement.hpp), and the reflection and rough orientation
// from the commanded landing layout. An anchor with fewer than dims measured pairs (a dead AD) is
// left out and the rest are still solved; a pair that was not measured between two live anchors
// takes its commanded distance for the MDS start only (the refinement uses measured pairs only).
#pragma once

#include "core/estimation/mds/shape_refinement.hpp"

namespace landloc::est {

struct AnchorSurvey {
  ShapeResult shape;          // refined, in the commanded layout's orientation
  MdsCoordinates mds;         // classical MDS alone, aligned the same way (for comparison)
  MdsStatus mds_status = MdsStatus::BadSize;
};

// `refiner` holds the workspace (static storage on the MCU).
AnchorSurvey survey_anchors(const PairSurvey& pairs, const MdsCoordinates& commanded, const ShapeRefinementConfig& config,
                            ShapeRefiner& refiner);

}  // namespace landloc::est
