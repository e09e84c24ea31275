#pragma once
// The assembly graph of a station as the tree thesis Fig. 6.2 draws (no Qt): parts are the
// leaves, each operation makes an inner node (the subassembly, its result) over the part it
// moves and its base, the root is the product. A base that is a fixture is drawn as a leaf of
// its own kind (the fixture where the operation is done). Laid out top-down: the root on top,
// leaves in depth-first order one slot apart, an inner node centred over its children.

#include <string>
#include <vector>

#include "station/station.h"

namespace fc::studio {

struct AssemblyTreeNode {
  enum class Kind { kPart, kFixture, kSubassembly, kProduct };
  Kind kind = Kind::kPart;
  std::string name;          // part, fixture, operation result or product name
  std::string operation;     // the operation that makes it (subassembly, product); "" else
  std::string fixture;       // where that operation is done ("" : on no fixture)
  std::vector<int> children; // node indices
  int parent = -1;
  int depth = 0;             // 0 : the root
  double x = 0.0;            // layout slot (leaves 0, 1, 2, ...), [slot]
};

struct AssemblyTreeEdge {
  int child = -1, parent = -1;
  bool moved = false;        // the part (or subassembly) the operation brings
  std::string label;         // moved edges: "op: part_frame = target_frame", else ""
};

struct AssemblyTree {
  std::vector<AssemblyTreeNode> nodes;
  std::vector<AssemblyTreeEdge> edges;
  int root = -1;             // -1 : no operations
  int depth = 0;             // the largest node depth
  int Find(const std::string& name) const;  // node index by name, -1 when absent
};

// The tree of spec.assembly. Operations whose results no later operation builds on are joined
// under one product node; a single one is the product itself (named spec.assembly.product).
AssemblyTree BuildAssemblyTree(const StationSpec& spec);

// "box_into_fixture: box_corner = fixture_corner (0.5 mm)" : the relation, tolerance in mm.
std::string RelationLabel(const AssemblyOperationSpec& op);

}  // namespace fc::studio
