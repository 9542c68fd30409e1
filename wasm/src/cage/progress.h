// Progress reporting and cancellation shared by the cage steps.
#pragma once

namespace cagedeform {

// Called with the step index (see CageStep in generate_cage.h) and the fraction of that step
// done; returning false cancels the computation (Status::Cancelled).
using ProgressCallback = bool (*)(void* context, int step, double fraction);

struct Progress {
  ProgressCallback callback = nullptr;
  void* context = nullptr;
  int step = 0;
  double offset = 0.0, scale = 1.0;  // a sub-step reports offset + scale * its own fraction
  // @return false when the caller asked to stop
  bool report(double fraction) const {
    return callback == nullptr || callback(context, step, offset + scale * fraction);
  }
  Progress part(double from, double to) const {
    Progress p = *this;
    p.offset = offset + scale * from;
    p.scale = scale * (to - from);
    return p;
  }
};

}  // namespace cagedeform
