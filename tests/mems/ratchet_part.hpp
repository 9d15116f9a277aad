#pragma once
// The ratchet of specs/parts/mems-parts.iinv (the same vertices, in metres), for the array tests.
#include "mems/polygon.hpp"

namespace iinv::mems::testing {

inline Polygon ratchet_part() {
  return *validate_polygon({{0, 0},
                            {4e-3, 0},
                            {4e-3, 3e-3},
                            {3e-3, 4e-3},
                            {3e-3, 3e-3},
                            {2e-3, 4e-3},
                            {2e-3, 3e-3},
                            {1e-3, 4e-3},
                            {1e-3, 3e-3},
                            {0, 4e-3}})
              .polygon;
}

}  // namespace iinv::mems::testing
