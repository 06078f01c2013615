#pragma once
/// \file
/// FishDef: the editable definition of a fish body (docs/architecture.md section 2, level 1). It
/// mirrors the fish YAML one to one; every default is written here once, as a member initialiser.
///
/// Frame and handedness (used everywhere in fishsim): x points forward (nose at the front), y up,
/// z to the fish's right; the frame is right-handed (forward x up = right). The fish's left is -z.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fish::sim {

/// The three unit classes of Tu's model (docs/model.md section b).
enum class UnitClass { kCross = 0, kMuscle = 1, kOther = 2 };
/// Number of unit classes.
inline constexpr int kNumUnitClasses = 3;
/// Lower-case name of a class ("cross", "muscle", "other").
const char* UnitClassName(UnitClass c);

/// The fish's sides. Left is -z, right is +z (see the file comment).
enum class Side { kLeft = 0, kRight = 1 };
/// Lower-case name of a side ("left", "right").
const char* SideName(Side s);

/// Number of muscle segments (front, middle, back; docs/model.md section b, "M1..M3").
inline constexpr int kNumMuscleSegments = 3;
/// Lower-case name of a muscle segment (0 "front", 1 "middle", 2 "back").
const char* SegmentName(int segment);

/// A point mass.
struct NodeDef {
  std::array<double, 3> position{0, 0, 0};  ///< Rest position, length units (x fwd, y up, z right).
  double mass = 1.0;                        ///< Mass, mass units; must be > 0.
};

/// Elasticity and viscosity shared by all units of one class (docs/model.md section c).
struct ClassConstants {
  double stiffness = 0.0;  ///< Elasticity c, force per length unit; >= 0.
  double damping = 0.0;    ///< Viscosity gamma, force per (length unit / s); >= 0.
};

/// A Voigt unit (spring in parallel with a dashpot) between two nodes.
struct UnitDef {
  int i = 0;                                 ///< First node index.
  int j = 0;                                 ///< Second node index; != i.
  UnitClass unit_class = UnitClass::kOther;  ///< Class; selects the default constants.
  std::optional<double> stiffness;           ///< Overrides the class elasticity when set.
  std::optional<double> damping;             ///< Overrides the class viscosity when set.
};

/// One muscle: a unit of class muscle, placed in a segment on one side.
struct MuscleDef {
  int unit = 0;             ///< Index into FishDef::units; that unit must have class kMuscle.
  int segment = 0;          ///< 0 front, 1 middle, 2 back.
  Side side = Side::kLeft;  ///< Side of the body the unit lies on.
};

/// An outer face for hydrodynamics, corners counter-clockwise seen from outside (so the normal
/// points out of the body). A triangle has 3 corners; a quadrilateral 4.
struct FaceDef {
  std::vector<int> corners;  ///< 3 or 4 distinct node indices.
};

/// A cross-section ring of four nodes, in the order top-right (+y,+z), top-left (+y,-z),
/// bottom-left (-y,-z), bottom-right (-y,+z). Used by the measurements (body frame).
using RingDef = std::array<int, 4>;

/// What a fish's constants were tuned for (fish key `calibration`): running it in other water
/// or at a larger step gives a warning (the scenario loader's), not silently wrong physics.
struct FishCalibration {
  std::string water_model;  ///< "tu", "lighthill" or "taylor" (a WaterModelName).
  /// Largest time step it was checked at with Tu's scheme (and symplectic Euler), s; > 0.
  double dt_s = 0.0;
  /// Largest time step it was checked at with the implicit midpoint, s; 0 (not stated) stands
  /// for dt_s.
  double midpoint_dt_s = 0.0;
  /// Largest time step it was checked at with the Rosenbrock-W method, s; 0 (not stated) stands
  /// for dt_s.
  double rosenbrock_w_dt_s = 0.0;
  /// The fish file's key of the largest checked step for an integrator (an IntegratorName):
  /// "midpoint_dt" for "implicit-midpoint" and "rosenbrock_w_dt" for "rosenbrock-w" when stated,
  /// else "dt".
  const char* LargestDtKey(std::string_view integrator) const {
    if (integrator == "implicit-midpoint" && midpoint_dt_s > 0) return "midpoint_dt";
    if (integrator == "rosenbrock-w" && rosenbrock_w_dt_s > 0) return "rosenbrock_w_dt";
    return "dt";
  }
  /// The largest checked step for an integrator (an IntegratorName), s: the value of
  /// LargestDtKey.
  double LargestDt(std::string_view integrator) const {
    const std::string_view key = LargestDtKey(integrator);
    return key == "midpoint_dt"       ? midpoint_dt_s
           : key == "rosenbrock_w_dt" ? rosenbrock_w_dt_s
                                      : dt_s;
  }
};

/// The whole body definition. The default is the docs/model.md section m fish (DefaultFishDef()).
struct FishDef {
  std::string name = "fish";       ///< Free-form label.
  std::vector<NodeDef> nodes;      ///< Point masses.
  std::vector<UnitDef> units;      ///< Voigt units.
  std::vector<MuscleDef> muscles;  ///< Every kMuscle unit, exactly once.
  std::vector<FaceDef> faces;      ///< Outer faces (hydrodynamics, display).
  std::array<ClassConstants, kNumUnitClasses> class_constants{};  ///< Indexed by UnitClass.
  /// Fully contracted muscle rest length as a fraction of its natural length, in (0, 1]
  /// (docs/model.md section d proposes 0.75; an activation a moves the rest length linearly from
  /// the natural length at a = 0 to this at a = 1).
  double contracted_ratio = 0.75;
  /// Rest length of a muscle whose fast (white) fibres are fully recruited, as a fraction of its
  /// natural length, in (0, contracted_ratio]; unset, the same as contracted_ratio. Sustained
  /// swimming runs on the slow (red) fibres, a fast-start recruits the white fibres of the whole
  /// myotome, which shorten further and faster (Rome et al. 1988, Nature 335:824; Jayne & Lauder
  /// 1994, J. Comp. Physiol. A 175:123). A MuscleCommand with fast_fibres set uses this range.
  std::optional<double> fast_contracted_ratio;
  /// Time scale s (> 0): every stiffness is multiplied by s^2 and every damping by s, so the
  /// body moves the same way s times faster (docs/model.md section n); stride length, amplitude
  /// and Strouhal number are unchanged. 1 keeps the constants as given.
  double time_scale = 1.0;
  /// When set (> 0), node positions are scaled uniformly about the nose so that the nose-to-tail
  /// extent along x equals this, in length units. Masses and constants are not changed.
  std::optional<double> body_length;
  int nose = 0;                                ///< Nose node index.
  std::vector<RingDef> rings;                  ///< Cross-section rings, head to tail (>= 2).
  std::array<int, 2> tail{0, 0};               ///< Tail-fin tips (top, bottom).
  std::optional<FishCalibration> calibration;  ///< What it was tuned for, when stated.
};

}  // namespace fish::sim
