#include "app/assembly_tree.h"

#include <algorithm>
#include <functional>
#include <map>
#include <sstream>

namespace fc::studio {

int AssemblyTree::Find(const std::string& name) const {
  for (size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].name == name) return static_cast<int>(i);
  return -1;
}

std::string RelationLabel(const AssemblyOperationSpec& op) {
  std::ostringstream s;
  s.precision(3);
  s << op.id << ": " << op.part_frame << " = " << op.target_frame << " (" << op.tolerance * 1000.0 << " mm)";
  return s.str();
}

AssemblyTree BuildAssemblyTree(const StationSpec& spec) {
  AssemblyTree t;
  const std::vector<AssemblyOperationSpec>& ops = spec.assembly.operations;
  if (ops.empty()) return t;
  auto is_fixture = [&](const std::string& n) {
    return std::any_of(spec.fixtures.begin(), spec.fixtures.end(), [&](const FixtureSpec& f) { return f.name == n; });
  };
  // the node that stands for a name now: the latest result that consumed it, else a new leaf
  std::map<std::string, int> current;
  auto leaf = [&](const std::string& name) {
    const auto it = current.find(name);
    if (it != current.end()) return it->second;
    AssemblyTreeNode n;
    n.kind = is_fixture(name) ? AssemblyTreeNode::Kind::kFixture : AssemblyTreeNode::Kind::kPart;
    n.name = name;
    t.nodes.push_back(n);
    return current[name] = static_cast<int>(t.nodes.size()) - 1;
  };
  std::map<std::string, std::string> fixture_of;  // result -> the fixture it was made in
  // results before the operations that build on them (the file may list them either way)
  std::vector<const AssemblyOperationSpec*> order;
  std::vector<bool> done(ops.size(), false);
  while (order.size() < ops.size()) {
    const size_t before = order.size();
    for (size_t i = 0; i < ops.size(); ++i) {
      if (done[i]) continue;
      bool ready = true;
      for (size_t j = 0; j < ops.size(); ++j)
        ready &= done[j] || j == i || (ops[j].result.empty() ? ops[j].id : ops[j].result) != ops[i].base;
      if (!ready) continue;
      done[i] = true;
      order.push_back(&ops[i]);
    }
    if (order.size() == before)  // a cycle (the planner refuses it): draw the rest as listed
      for (size_t i = 0; i < ops.size(); ++i)
        if (!done[i]) {
          done[i] = true;
          order.push_back(&ops[i]);
        }
  }
  for (const AssemblyOperationSpec* opp : order) {
    const AssemblyOperationSpec& op = *opp;
    const int moved = leaf(op.moved);
    const int base = leaf(op.base);
    AssemblyTreeNode n;
    n.kind = AssemblyTreeNode::Kind::kSubassembly;
    n.name = op.result.empty() ? op.id : op.result;
    n.operation = op.id;
    n.fixture = is_fixture(op.base) ? op.base : (fixture_of.count(op.base) ? fixture_of[op.base] : "");
    fixture_of[n.name] = n.fixture;
    n.children = {moved};
    if (base != moved) n.children.push_back(base);   // a part moved again within its subassembly
    t.nodes.push_back(n);
    const int me = static_cast<int>(t.nodes.size()) - 1;
    for (int c : t.nodes[me].children) t.nodes[c].parent = me;
    t.edges.push_back({moved, me, true, RelationLabel(op)});
    if (base != moved) t.edges.push_back({base, me, false, ""});
    // what the operation consumed is the subassembly from now on
    current[op.moved] = current[op.base] = current[n.name] = me;
  }
  std::vector<int> tops;
  for (size_t i = 0; i < t.nodes.size(); ++i)
    if (t.nodes[i].parent < 0) tops.push_back(static_cast<int>(i));
  if (tops.size() == 1) {
    t.root = tops[0];
    if (t.nodes[t.root].kind == AssemblyTreeNode::Kind::kSubassembly) {
      t.nodes[t.root].kind = AssemblyTreeNode::Kind::kProduct;
      if (!spec.assembly.product.empty()) t.nodes[t.root].name = spec.assembly.product;
    }
  } else {
    AssemblyTreeNode p;
    p.kind = AssemblyTreeNode::Kind::kProduct;
    p.name = spec.assembly.product.empty() ? "product" : spec.assembly.product;
    p.children = tops;
    t.nodes.push_back(p);
    t.root = static_cast<int>(t.nodes.size()) - 1;
    for (int c : tops) {
      t.nodes[c].parent = t.root;
      t.edges.push_back({c, t.root, false, ""});
    }
  }
  // layout: depth from the root, leaves one slot apart in depth-first order
  double next_slot = 0.0;
  std::function<void(int, int)> place = [&](int i, int depth) {
    AssemblyTreeNode& n = t.nodes[i];
    n.depth = depth;
    t.depth = std::max(t.depth, depth);
    if (n.children.empty()) {
      n.x = next_slot;
      next_slot += 1.0;
      return;
    }
    double sum = 0.0;
    for (int c : t.nodes[i].children) {
      place(c, depth + 1);
      sum += t.nodes[c].x;
    }
    t.nodes[i].x = sum / static_cast<double>(t.nodes[i].children.size());
  };
  place(t.root, 0);
  return t;
}

}  // namespace fc::studio
