# The tests scripts/test-sanitizers leaves out (ctest -LE heavy_calibration): each runs full
# calibrations (Ceres over simulated WLTCs) and took 40-120 s each under ASan + UBSan at -O1 on 2
# busy cores, the CLI ones 66-207 s (docs/reliability.md, "Sanitizers"). The same code runs in the
# sanitizer build through the short calibration tests that stay in (refusals, gear
# identification, `lab2road calibrate` on bad data), and in the normal suite.
# Included by ctest (tests/CMakeLists.txt) after the discovered tests; a name that no longer exists
# is ignored. Parameterised tests are named as ctest lists them (with their `# GetParam()`).
set_tests_properties(
  [=[Calibration.RecoversTheWillansLineFromNoisyPerSecondCo2]=]
  [=[Calibration.TellsTheColdPenaltysShapeFromTheWarmUp]=]
  [=[Calibration.ExtendedShapeFitsCo2mpasTermsWhenAsked]=]
  [=[Calibration.RecoversIdleGearsThermostatAndWarmUp]=]
  [=[Calibration.RecoversACo2DelayByCrossCorrelation]=]
  [=[Calibration.TellsAFuelCutDelayFromAnAnalysersLag]=]
  [=[Calibration.TellsATraceSmoothingFromAnAnalysersLag]=]
  [=[Calibration.FitsAConvertersStallSpeedFromTheEngineSpeedAtLaunch]=]
  [=[Calibration.FitsAConvertersDragAtRestFromTheStandstillsFuel]=]
  [=[Calibration.WithoutTheEngineSpeedTheConvertersDragStaysGeneric]=]
  [=[Calibration.AManualHasNoConverterToFit]=]
  [=[Calibration.FromBagsFitsOnlyWhatFourValuesSupport]=]
  [=[Calibration.AFrozenEngineSpeedSensorIsNotFittedAndSaysWhy]=]
  [=[Calibration.AGappySignalIsRefusedNotFilledWithDefaults]=]
  [=[Calibration.IsDeterministic]=]
  [=[Calibration.StartStopFromEngineOffPeriods]=]
  [=[Calibration.AMeasuredGearGivesTheRatiosAndTheShifts]=]
  [=[Diagnosis.LocatesTheGapWhereTheEffectActs]=]
  [=[Diagnosis/HighLoadHiddenEffectTest.IsNamedAndShrinksTheGap/"gasoline_manual"]=]
  [=[Diagnosis/HighLoadHiddenEffectTest.IsNamedAndShrinksTheGap/"diesel_automatic"]=]
  [=[Diagnosis/HiddenEffectTest.IsTheBestCandidateAndIsNamed/gasoline_manual_aero_drag  # GetParam() = gasoline_manual/aero_drag]=]
  [=[Diagnosis/HiddenEffectTest.IsTheBestCandidateAndIsNamed/gasoline_manual_altitude_engine  # GetParam() = gasoline_manual/altitude_engine]=]
  [=[Diagnosis/HiddenEffectTest.IsTheBestCandidateAndIsNamed/gasoline_manual_auxiliary_load_ambient  # GetParam() = gasoline_manual/auxiliary_load_ambient]=]
  [=[Diagnosis/HiddenEffectTest.IsTheBestCandidateAndIsNamed/gasoline_manual_auxiliary_load_constant  # GetParam() = gasoline_manual/auxiliary_load_constant]=]
  [=[Diagnosis/HiddenEffectTest.IsTheBestCandidateAndIsNamed/gasoline_manual_cold_start  # GetParam() = gasoline_manual/cold_start]=]
  [=[Diagnosis/HiddenEffectTest.IsTheBestCandidateAndIsNamed/gasoline_manual_payload_mass  # GetParam() = gasoline_manual/payload_mass]=]
  [=[Diagnosis/HiddenEffectTest.IsTheBestCandidateAndIsNamed/gasoline_manual_rolling_resistance  # GetParam() = gasoline_manual/rolling_resistance]=]
  [=[Diagnosis/HiddenEffectTest.IsTheBestCandidateAndIsNamed/diesel_automatic_aero_drag  # GetParam() = diesel_automatic/aero_drag]=]
  [=[Diagnosis/HiddenEffectTest.IsTheBestCandidateAndIsNamed/diesel_automatic_altitude_engine  # GetParam() = diesel_automatic/altitude_engine]=]
  [=[Diagnosis/HiddenEffectTest.IsTheBestCandidateAndIsNamed/diesel_automatic_auxiliary_load_ambient  # GetParam() = diesel_automatic/auxiliary_load_ambient]=]
  [=[Diagnosis/HiddenEffectTest.IsTheBestCandidateAndIsNamed/diesel_automatic_auxiliary_load_constant  # GetParam() = diesel_automatic/auxiliary_load_constant]=]
  [=[Diagnosis/HiddenEffectTest.IsTheBestCandidateAndIsNamed/diesel_automatic_cold_start  # GetParam() = diesel_automatic/cold_start]=]
  [=[Diagnosis/HiddenEffectTest.IsTheBestCandidateAndIsNamed/diesel_automatic_payload_mass  # GetParam() = diesel_automatic/payload_mass]=]
  [=[Diagnosis/HiddenEffectTest.IsTheBestCandidateAndIsNamed/diesel_automatic_rolling_resistance  # GetParam() = diesel_automatic/rolling_resistance]=]
  [=[SpecProperty.CalibrationOnARandomCarsSyntheticTripNeverCrashes]=]
  [=[CalibrateGoals.DemoCalibratedOnWltpHPredictsWltpL]=]
  [=[CalibrateGoals.DemoCalibratedOnWltpLPredictsWltpH]=]
  [=[CalibrateGoals.CamryCalibratedOnUddsPredictsHwfet]=]
  [=[CalibrateGoals.SeatLeonCalibratedOnUrbanTripPredictsMotorwayEngineSpeedAndCoolant]=]
  [=[Diagnose.TheLighterWltpLCarIsFoundAsLessMassAndTheGapCloses]=]
  [=[Diagnose.AtTheTestsOwnConditionsThereIsNothingToName]=]
  [=[Diagnose.CalibratesOnTheLabTripWhenGivenASpec]=]
  [=[Diagnosis/NoHiddenEffectTest.AnswersNone/"gasoline_manual"]=]
  [=[Diagnosis/NoHiddenEffectTest.AnswersNone/"diesel_automatic"]=]
  [=[Diagnosis/NoHiddenEffectTest.AnswersNone/"gasoline_automatic"]=]
  [=[CalibrateModelFile.WillansShapeIsClassicUnlessExtendedIsAsked]=]
  [=[CalibrateModelFile.CamryWithoutEngineSpeedHasNoGearsAndSaysWhy]=]
  [=[CalibrateBadData.ADelayedFuelSignalIsFoundAsATimeShift]=]
  [=[CalibrateModelFile.CalibratingTwiceGivesTheSameBytes]=]
  # The electric diagnoses (issue 16): 4-5 s of CPU each in Release, a full diagnosis of five trips.
  [=[Diagnosis/ElectricHiddenEffectTest.IsNamedAndShrinksTheGap/bolt_like_battery_cold  # GetParam() = bolt_like/battery_cold]=]
  [=[Diagnosis/ElectricHiddenEffectTest.IsNamedAndShrinksTheGap/bolt_like_cabin_heating  # GetParam() = bolt_like/cabin_heating]=]
  [=[Diagnosis/ElectricHiddenEffectTest.IsNamedAndShrinksTheGap/bolt_like_auxiliary_load_constant  # GetParam() = bolt_like/auxiliary_load_constant]=]
  [=[Diagnosis/ElectricHiddenEffectTest.IsNamedAndShrinksTheGap/bolt_like_payload_mass  # GetParam() = bolt_like/payload_mass]=]
  [=[Diagnosis/ElectricHiddenEffectTest.IsNamedAndShrinksTheGap/model3_like_battery_cold  # GetParam() = model3_like/battery_cold]=]
  [=[Diagnosis/ElectricHiddenEffectTest.IsNamedAndShrinksTheGap/model3_like_cabin_heating  # GetParam() = model3_like/cabin_heating]=]
  [=[Diagnosis/ElectricHiddenEffectTest.IsNamedAndShrinksTheGap/model3_like_auxiliary_load_constant  # GetParam() = model3_like/auxiliary_load_constant]=]
  [=[Diagnosis/ElectricHiddenEffectTest.IsNamedAndShrinksTheGap/model3_like_payload_mass  # GetParam() = model3_like/payload_mass]=]
  [=[Diagnosis/ElectricNoHiddenEffectTest.AnswersNone/"bolt_like"]=]
  [=[Diagnosis/ElectricNoHiddenEffectTest.AnswersNone/"model3_like"]=]
  [=[Diagnose.AnElectricCarsTripsAreComparedInBatteryEnergy]=]
  # The slowest of the normal instrumented run on the clean clone of 2026-12-18 (CTestCostData): the
  # winter diagnoses 132 and 54 s, the hybrid calibrations 11-17 s each, the high-load fit 25 s; with
  # them the CI took 31 minutes here.
  [=[Diagnosis/WinterColdStartTest.IsNamed/"gasoline_manual"]=]
  [=[Diagnosis/WinterColdStartTest.IsNamed/"diesel_automatic"]=]
  [=[Calibration.ScalesTheHighLoadExtraWhereTheTripReachesHighLoad]=]
  [=[HybridDemoCalibration.KeepsTheFitsThatLowerItsError]=]
  [=[HybridDemoCalibration.ReproducesEachPhasesCo2Within6PercentNotThe2PercentGoal]=]
  [=[HybridDemoCalibration.FollowsTheStateOfChargeWithin2PointsRmsNotThe3PointGoal]=]
  [=[PluginDemoCalibration.FitsAsAHybridAndSaysWhatItsTestCannotShow]=]
  [=[PluginDemoCalibration.ReproducesEachPhasesCo2Within6PercentNotThe2PercentGoal]=]
  [=[PluginDemoCalibration.FollowsTheStateOfChargeWithin2PointsAtWorst]=]
  [=[CalibrateHybrid.WritesAModelWhoseCycleReproducesTheDemosPhases]=]
  # The hybrid diagnoses (issue 16 item 6): a hybrid calibration on two WLTCs and a diagnosis of five
  # trips each (docs/diagnosis.md, Hybrids; the run times there).
  [=[Diagnosis.AHybridsHiddenExtraLoadIsNamedAndShrinksTheGap]=]
  [=[Diagnosis/HybridNoHiddenEffectTest.AnswersNone/"prius_like"]=]
  [=[Diagnosis/HybridNoHiddenEffectTest.AnswersNone/"p2_like"]=]
  [=[Diagnose.AHybridsExtraLoadIsTheBestCandidateOnGeneratedTrips]=]
  PROPERTIES LABELS heavy_calibration)

# The SUMO runs that take longest instrumented (CTestCostData of build-sanitize on a clean clone:
# 63-203 s each, a third of the instrumented suite's test time between them): full runs of the town
# or of SUMO's A10KW. They take turns with the heavy_calibration tests (scripts/test-sanitizers: one
# slice per run); the other Run.*, Replay.* and RunClasses.* tests stay in every run.
set_tests_properties(
  [=[Run.TwoRunsGiveIdenticalOutputs]=]
  [=[Run.EdgesVehiclesAndNetworkAddUpToTheSameTotals]=]
  [=[Replay.GivesTheLiveRunsTotalsFromSumosTrajectory]=]
  [=[RunScenarioForms.ASpeedLimitTakesEffectOnASumoConfigurationRootedGzippedScenario]=]
  [=[RunClasses.SumosA10kwRunsWithTrucksModelled]=]
  PROPERTIES LABELS heavy_run)
