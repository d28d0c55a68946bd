// A parallel hybrid's held engine load (HybridParams::engine_load_bmep_bar) from its measured trace:
// where the engine runs, the brake load it gave, from the wheels' demand through the driveline at the
// measured engine speed and the motor's shaft power that the drive battery's measured power implies
// (the motor's map inverted). A strategy that shifts the load point holds it near one value while the
// battery takes the rest; the fit is its robust centre. Internal to the calibration.
#pragma once

#include <ceres/ceres.h>

namespace lab2road::calibration {

// One engine-on sample, for the block {held load, bar}: the held load less the sample's, in units of
// the noise (Huber's loss beyond it: where the motor's limit or the battery's stops the shift, or the
// engine warms up, the sample's load is not the held one).
struct EngineLoadResidual {
  double sample_bmep_bar, noise_bar;
  template <typename T>
  bool operator()(const T* held_bmep_bar, T* residual) const {
    residual[0] = (held_bmep_bar[0] - sample_bmep_bar) / noise_bar;
    return true;
  }
  static ceres::CostFunction* Create(double sample_bmep_bar, double noise_bar) {
    return new ceres::AutoDiffCostFunction<EngineLoadResidual, 1, 1>(
        new EngineLoadResidual{sample_bmep_bar, noise_bar});
  }
};

}  // namespace lab2road::calibration
