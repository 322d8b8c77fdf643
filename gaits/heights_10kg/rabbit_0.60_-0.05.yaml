format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29872363544552438
  theta_minus: 0.47448998066150538
bezier:
  degree: 5
  coefficients:
    q31: [-0.48936104827427473, -0.39291470631654268, -0.023452037215172122, 0.055586220751562235, 0.15200432414330406, 0.36073950977870139]
    q32: [0.36073950977870139, 0.28749110670197076, 0.3345339491220537, -0.8671444045165585, -0.89064504401147915, -0.48936104827427473]
    q41: [0.17718281878935155, 0.11053463390487302, 1.7280117675458708e-17, 2.8425159488397809e-17, 0, 0.023408934897458916]
    q42: [0.023408934897458916, 0.22491996631939234, 0.91235298221653549, 1.8, 1.2230831760702137, 0.17718281878935155]
properties:
  dtheta_plus: 1.0386708965531424
  step_length: 0.59999999999999998
  step_height: -0.050000000000000003
  step_duration: 0.95837048324754592
  speed: 0.62606268712161572
  max_abs_torque: 21.82136547499843
  min_normal_force_mg: 0.59196473914130976
  max_friction_ratio: 0.50001079644154056
  swing_clearance_mid: 0.16045381545448828
  cost_of_transport: 0.14267093692124283
  torque_cost: 228.61862628152309
  zero_dynamics_eigenvalue: 0.45909368714027582
  impact_friction_ratio: 0.42043946339082477
  liftoff_velocity: 0.55655186652370747
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.6 m, height -0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 228.619
  max_constraint_violation: 6.3914e-06
  feasible: true
  evaluations: 716
  seconds: 0.122153
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.5
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -1.21629e-07
  constraint.eigenvalue: -0.440906
  constraint.phase_velocity: -5.48004
  constraint.torque_q31: -0.978837
  constraint.torque_q32: -0.991751
  constraint.torque_q41: -0.999137
  constraint.torque_q42: -0.988556
  constraint.normal_force: -0.391965
  constraint.friction+: 6.3914e-06
  constraint.friction-: -0.34872
  constraint.torso: -0.785707
  constraint.clearance: 1.29256e-06
  constraint.corner_previous_front: -0.672615
  constraint.corner_current_front: -2.28471
  constraint.clearance_mid: -2.20908
  constraint.swing_descent: -2.10579
  constraint.impact_friction+: -0.848496
  constraint.impact_friction-: -0.0733419
  constraint.liftoff: -0.281648
