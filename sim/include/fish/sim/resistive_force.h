#pragma once
/// \file
/// Taylor's resistive force on the fish's backbone sections (Taylor 1952, "Analysis of the
/// swimming of long and narrow animals", Proc. R. Soc. A 214:158): each short piece of the body
/// feels the force a piece of a long straight cylinder would feel at the same velocity and
/// inclination, split into crossflow (form) drag on the velocity across the section and skin
/// friction on the velocity along it. The resistive partner of Lighthill's reactive force
/// (reactive_force.h) in WaterModel::kTaylor; docs/water.md derives and calibrates it.

#include "fish/sim/model.h"
#include "fish/sim/reactive_force.h"
#include "fish/sim/types.h"
#include "fish/sim/water_force.h"

namespace fish::sim {

/// Mean skin-friction coefficient of a flat plate at Reynolds number re (SkinFrictionLaw), with
/// re held at least min_reynolds. Dimensionless.
double SkinFrictionCoefficient(SkinFrictionLaw law, double re, double min_reynolds);

/// The section lengths of the resistive force: each station's depth, width and perimeter
/// (BackboneStation, at rest) integrated over its share of the backbone, the half of each
/// neighbouring segment, with the size linear between stations: over the half of a segment of
/// length l next to a station of size q_j, with q_k the neighbour's,
///   int q ds = (l / 2)(3 q_j + q_k) / 4.
/// Segment lengths from the current station centroids (scratch.c). Length units^2.
struct ResistiveAreas {
  double depth = 0.0;      ///< Projected area seen by a sideways flow, int h ds.
  double width = 0.0;      ///< Projected area seen by an up-down flow, int w ds.
  double perimeter = 0.0;  ///< Wetted area, int P ds.
};

/// Taylor's resistive kernel. At each node k of station j (N_j nodes), with the station's frame
/// from the reactive kernel (tangent t toward the nose, lateral normal n, and b = n x t up; in
/// frames, which ComputeReactiveForces must have filled for these positions and velocities) and
/// v the node's velocity minus the current, v_n = v . n, v_b = v . b, v_t = v . t and
/// |v_N| = sqrt(v_n^2 + v_b^2):
///   f = -(rho / 2) [C_D |v_N| (A_h v_n n + A_w v_b b) + k C_f(Re) A_P |v_t| v_t t] / N_j,
/// with A_h, A_w, A_P the station's ResistiveAreas, C_D the crossflow drag coefficient, C_f the
/// flat-plate law at Re = |v_t| L / nu (L the body length; Taylor 1952's crossflow principle
/// for the normal part, the flat plate for the tangential part), k the friction factor and rho
/// the density (ReactiveDensity). Each node's force opposes its velocity (f . v <= 0): the
/// kernel only dissipates. Writes force whole, force units. Allocates nothing.
void ComputeResistiveForces(const FishModel& model, const NodeMatrix& velocities,
                            const WaterParams& water, const ReactiveScratch& frames,
                            NodeMatrix& force);

/// Station j's ResistiveAreas for station centroids c (the kernel's integration, exposed for
/// tests and the drag audit).
ResistiveAreas StationResistiveAreas(const FishModel& model, const std::vector<Vec3>& c, int j);

}  // namespace fish::sim
