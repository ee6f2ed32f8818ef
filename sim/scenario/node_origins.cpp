#include "sim/scenario/node_origins.hpp"

namespace smartobj::sim::scenario {

namespace {

thread_local const NodeOrigins* active_origins = nullptr;

std::pair<int, int> mark_key(const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  return {m.line, m.column};
}

}  // namespace

void NodeOrigins::add(const YAML::Node& node, SourceLocation where) {
  if (!node.IsDefined() || find(node)) return;
  by_mark_[mark_key(node)].emplace_back(node, std::move(where));
}

void NodeOrigins::add_subtree(const YAML::Node& root, const std::string& file) {
  if (!root.IsDefined()) return;
  const YAML::Mark m = root.Mark();
  add(root, {file, m.line + 1, m.column + 1});
  if (root.IsMap()) {
    for (const auto& kv : root) {
      add_subtree(kv.first, file);
      add_subtree(kv.second, file);
    }
  } else if (root.IsSequence()) {
    for (const auto& item : root) add_subtree(item, file);
  }
}

void NodeOrigins::add_key(const YAML::Node& made, const SourceLocation& original) { add(made, original); }

const SourceLocation* NodeOrigins::find(const YAML::Node& node) const {
  if (!node.IsDefined()) return nullptr;
  const auto bucket = by_mark_.find(mark_key(node));
  if (bucket == by_mark_.end()) return nullptr;
  for (const auto& [recorded, where] : bucket->second)
    if (recorded.is(node)) return &where;
  return nullptr;
}

const NodeOrigins* NodeOrigins::active() { return active_origins; }

NodeOrigins::Scope::Scope(const NodeOrigins& origins) : previous_(active_origins) { active_origins = &origins; }
NodeOrigins::Scope::~Scope() { active_origins = previous_; }

}  // namespace smartobj::sim::scenario
