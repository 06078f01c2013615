#include "fish/sim/default_fish.h"

namespace fish::sim {
namespace {

// Section m's rings: x position, half-height = half-width, and the mass of each of the 4 nodes.
struct RingSpec {
  double x;
  double half;
  double mass;
};
constexpr RingSpec kRings[5] = {
    {-5, 2, 6.6}, {-10, 3, 11.0}, {-15, 2, 6.6}, {-20, 1, 1.1}, {-22, 0.8, 1.1}};

void AddUnit(FishDef& def, int i, int j, UnitClass c) { def.units.push_back({i, j, c, {}, {}}); }

}  // namespace

FishDef DefaultFishDef() {
  FishDef def;
  def.name = "tu-section-m";

  // Nodes: nose 0; ring k (0-based) holds nodes 4k+1..4k+4 in RingDef order
  // (top-right, top-left, bottom-left, bottom-right); tail-fin tips 21 (top), 22 (bottom).
  def.nodes.push_back({{0, 0, 0}, 1.1});
  for (const RingSpec& r : kRings) {
    const int b = static_cast<int>(def.nodes.size());
    def.nodes.push_back({{r.x, r.half, r.half}, r.mass});
    def.nodes.push_back({{r.x, r.half, -r.half}, r.mass});
    def.nodes.push_back({{r.x, -r.half, -r.half}, r.mass});
    def.nodes.push_back({{r.x, -r.half, r.half}, r.mass});
    def.rings.push_back({b, b + 1, b + 2, b + 3});
  }
  def.nodes.push_back({{-26, 3, 0}, 0.165});
  def.nodes.push_back({{-26, -3, 0}, 0.165});
  def.nose = 0;
  def.tail = {21, 22};

  // Units, in the order of docs/model.md section b's enumeration. Head spokes: other.
  for (int a = 0; a < 4; ++a) AddUnit(def, 0, 1 + a, UnitClass::kOther);
  // Rings: four edges (other) and two diagonals (cross).
  for (const RingDef& r : def.rings) {
    for (int a = 0; a < 4; ++a) AddUnit(def, r[a], r[(a + 1) % 4], UnitClass::kOther);
    AddUnit(def, r[0], r[2], UnitClass::kCross);
    AddUnit(def, r[1], r[3], UnitClass::kCross);
  }
  // Body segments between consecutive rings: four lengthwise edges (muscles in the first three
  // gaps, other in the fourth) and two diagonals on each of the four side faces (cross).
  for (int s = 0; s < 4; ++s) {
    const int b = def.rings[s][0];
    const UnitClass lengthwise = s < kNumMuscleSegments ? UnitClass::kMuscle : UnitClass::kOther;
    for (int a = 0; a < 4; ++a) {
      if (lengthwise == UnitClass::kMuscle) {
        // Corners 0 and 3 of a ring lie on +z (right), corners 1 and 2 on -z (left).
        const Side side = (a == 0 || a == 3) ? Side::kRight : Side::kLeft;
        def.muscles.push_back({static_cast<int>(def.units.size()), s, side});
      }
      AddUnit(def, b + a, b + 4 + a, lengthwise);
    }
    for (int a = 0; a < 4; ++a) {
      const int a1 = (a + 1) % 4;
      AddUnit(def, b + a, b + 4 + a1, UnitClass::kCross);
      AddUnit(def, b + a1, b + 4 + a, UnitClass::kCross);
    }
  }
  // Tail: ring 5 to the fin tips. Top corners to the top tip and bottom corners to the bottom tip
  // are other; the crossing pairs are cross; the fin's trailing edge (21,22) is other.
  const RingDef& r5 = def.rings[4];
  AddUnit(def, r5[0], 21, UnitClass::kOther);
  AddUnit(def, r5[1], 21, UnitClass::kOther);
  AddUnit(def, r5[2], 22, UnitClass::kOther);
  AddUnit(def, r5[3], 22, UnitClass::kOther);
  AddUnit(def, 21, 22, UnitClass::kOther);
  AddUnit(def, r5[0], 22, UnitClass::kCross);
  AddUnit(def, r5[3], 21, UnitClass::kCross);
  AddUnit(def, r5[1], 22, UnitClass::kCross);
  AddUnit(def, r5[2], 21, UnitClass::kCross);

  // Outer faces, counter-clockwise seen from outside. Section b lists them for a ring order that
  // is the mirror image (z -> -z) of section m's, so every section b face is reversed here; the
  // model test checks that all 24 normals point outward and that they close a positive volume.
  const RingDef& r1 = def.rings[0];
  for (int a = 0; a < 4; ++a) def.faces.push_back({{0, r1[(a + 1) % 4], r1[a]}});
  for (int s = 0; s < 4; ++s) {
    const RingDef& front = def.rings[s];
    const RingDef& back = def.rings[s + 1];
    for (int a = 0; a < 4; ++a) {
      const int a1 = (a + 1) % 4;
      def.faces.push_back({{front[a], front[a1], back[a1], back[a]}});
    }
  }
  def.faces.push_back({{r5[0], r5[1], 21}});      // top triangle
  def.faces.push_back({{r5[2], r5[3], 22}});      // bottom triangle
  def.faces.push_back({{r5[1], r5[2], 22, 21}});  // left (-z) quad
  def.faces.push_back({{r5[3], r5[0], 21, 22}});  // right (+z) quad

  def.class_constants[static_cast<int>(UnitClass::kCross)] = {38.0, 0.1};
  def.class_constants[static_cast<int>(UnitClass::kMuscle)] = {28.0, 0.1};
  def.class_constants[static_cast<int>(UnitClass::kOther)] = {30.0, 0.1};
  return def;
}

}  // namespace fish::sim
