#pragma once
// Which file a YAML node was read from, in a scenario made of several texts (`base:` files, a `generator:`'s
// output). The overlay puts the base's nodes into the child's tree with the base's line numbers; an error at one
// of them must name the base file, not the child at a line the child may not even have.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "sim/scenario/source_location.hpp"

namespace smartobj::sim::scenario {

class NodeOrigins {
 public:
  // Every node of `root`'s subtree not recorded yet (a base's own base was recorded first) came from `file`.
  void add_subtree(const YAML::Node& root, const std::string& file);
  // A key the overlay made anew in the child's mapping (it has no position) stands for `original`'s key.
  void add_key(const YAML::Node& made, const SourceLocation& original);
  // The recorded place of `node`, if it is one the overlay brought in.
  const SourceLocation* find(const YAML::Node& node) const;

  // The origins location_of() consults on this thread while a load is under way (none outside one).
  static const NodeOrigins* active();
  class Scope {
   public:
    explicit Scope(const NodeOrigins& origins);
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    const NodeOrigins* previous_;
  };

 private:
  void add(const YAML::Node& node, SourceLocation where);
  // Bucketed by position; nodes of two files can share one, so a bucket's nodes are told apart by identity.
  std::map<std::pair<int, int>, std::vector<std::pair<YAML::Node, SourceLocation>>> by_mark_;
};

}  // namespace smartobj::sim::scenario
