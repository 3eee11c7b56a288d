#include "tbots/core/lab.hpp"

namespace tbots {

Wall border_wall(const Lab& lab) {
  return Wall{4.0, {{0.0, 0.0}, {lab.width, 0.0}, {lab.width, lab.height}, {0.0, lab.height}}};
}

}  // namespace tbots
