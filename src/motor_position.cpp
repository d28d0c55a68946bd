#include "motor_position.hpp"

namespace lab2road {

double motor_speed_at_position_radps(MotorPosition position, const DrivelineSpeeds& speeds, double motor_ratio) {
  switch (position) {
    case MotorPosition::p0:
    case MotorPosition::p1:
      return speeds.crank_radps * motor_ratio;
    case MotorPosition::p2:
      return speeds.gearbox_input_radps * motor_ratio;
    case MotorPosition::p3:
      return speeds.gearbox_output_radps * motor_ratio;
    case MotorPosition::p4:
      return speeds.wheel_radps * motor_ratio;
  }
  return 0.0;
}

}  // namespace lab2road
