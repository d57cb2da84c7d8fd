#pragma once
#include "controller/common/types.h"

namespace handover {

// A common Panda home: TCP about 0.31 m in front of the base, 0.49 m up, pointing down.
inline Vec7 pandaHome() {
  constexpr double kPi = 3.14159265358979323846;
  return (Vec7() << 0, -kPi / 4, 0, -3 * kPi / 4, 0, kPi / 2, kPi / 4).finished();
}

}  // namespace handover
