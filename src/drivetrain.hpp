// Drivetrain: final drive, gearbox torque losses (hot and cold sets), and the launch device
// (a slipping clutch, or a torque converter) between engine and gearbox.
#pragma once

namespace lab2road {

// CO2MPAS's gearbox loss model: T_in = (T_out + constant + per_rpm·n_in) / efficiency when driving;
// on overrun the losses still brake: T_in = T_out·efficiency + constant + per_rpm·n_in (less torque
// reaches the engine).
struct GearboxLoss {
  double constant_nm = 0.0;
  double per_rpm_nm = 0.0;
  double efficiency = 1.0;
};

struct DrivetrainParams {
  double final_drive_ratio = 3.5;
  double final_drive_efficiency = 1.0;  // 0.98 with four driven wheels
  GearboxLoss hot;                      // at the hot reference oil temperature
  GearboxLoss cold;                     // at the cold reference
  double cold_reference_c = 40.0;
  double hot_reference_c = 80.0;
  // Winter: below the lab's 23 °C the oil is thicker still than at the cold reference; its loss torque
  // rises by this fraction per K (CO2MPAS's own sets rise about 1 %/K from 80 to 40 °C; docs/model.md).
  double winter_loss_per_k = 0.01;
  bool torque_converter = false;
  double converter_stall_speed_rpm = 2200.0;  // engine speed at stall with maximum torque
  double converter_stall_torque_ratio = 1.9;
  double converter_coupling_speed_ratio = 0.87;  // above it, no torque multiplication
  double converter_lockup_speed_mps = 13.3;      // 48 km/h (CO2MPAS)
  // Engine torque the converter absorbs at rest in Drive, brakes on.
  double converter_standstill_torque_nm = 0.0;
  double clutch_launch_speed_rpm = 0.0;  // engine speed held while a clutch slips at launch
};

// CO2MPAS's defaults, linear in the engine's maximum torque.
void set_generic_gearbox_losses(DrivetrainParams& drivetrain, double max_torque_nm, bool torque_converter);

// Gearbox input torque (at the gearbox input speed) for an output torque; oil temperature picks
// between the cold and the hot loss sets, linearly between the references; below the lab's 23 °C the
// loss torque rises by winter_loss_per_k per K.
double gearbox_input_torque_nm(const DrivetrainParams& drivetrain, double output_torque_nm, double input_speed_rpm,
                               double oil_temp_c);

struct CouplingPoint {
  double engine_speed_rpm;
  double engine_torque_nm;
};

// Engine side of the launch device for a gearbox input speed and torque. A clutch slips in 1st gear
// while the gearbox input is below `clutch_launch_speed_rpm`, and in any gear below idle (torque
// passes unchanged, the engine speed is held); an
// unlocked converter slips as n_e = sqrt(n_t² + n_stall²·T/T_max) and multiplies torque below its
// coupling point. Above lock-up or when locked, engine and gearbox input turn together.
CouplingPoint couple_engine(const DrivetrainParams& drivetrain, double gearbox_speed_rpm, double gearbox_torque_nm,
                            double vehicle_speed_mps, double idle_speed_rpm, double max_torque_nm, int gear);

}  // namespace lab2road
