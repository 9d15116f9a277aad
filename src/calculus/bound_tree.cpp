#include "calculus/bound_tree.hpp"

namespace iinv::calc {

std::size_t tree_size(const BoundNode& n) {
  std::size_t size = 1;
  for (const BoundChild& c : n.children) size += tree_size(c.node);
  return size;
}

}  // namespace iinv::calc
