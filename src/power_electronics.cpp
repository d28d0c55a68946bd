#include "power_electronics.hpp"

namespace lab2road {

double inverter_dc_w(const PowerElectronicsParams& electronics, double ac_w) {
  return ac_w >= 0.0 ? ac_w / electronics.inverter_efficiency : ac_w * electronics.inverter_efficiency;
}

double inverter_ac_w(const PowerElectronicsParams& electronics, double dc_w) {
  return dc_w >= 0.0 ? dc_w * electronics.inverter_efficiency : dc_w / electronics.inverter_efficiency;
}

double dcdc_input_w(const PowerElectronicsParams& electronics, double load_w) {
  return load_w / electronics.dcdc_efficiency;
}

}  // namespace lab2road
