format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17097703069343662
  theta_minus: 0.63061786352491889
bezier:
  degree: 5
  coefficients:
    q31: [-0.17199554890678187, 0.047874286011956341, 0.22850870942088738, 0.31404069046519018, 0.43341707502683546, 0.52954662725870971]
    q32: [0.52954662725870971, 0.42991474018943826, -0.015031798905458709, -0.6422095386274953, -0.4844755010938363, -0.17199554890678187]
    q41: [0.15514552055773925, 0.010210944648193665, 0, 0, 0.1681059373937967, 0.35525095666346707]
    q42: [0.35525095666346707, 0.74575599193625985, 1.7999999999999998, 1.8, 1.1781498922057918, 0.15514552055773925]
properties:
  dtheta_plus: 1.2819571152271012
  step_length: 0.60000000000000009
  step_height: -0.14999999999999999
  step_duration: 0.60359010187108619
  speed: 0.99405208624204233
  max_abs_torque: 26.38827884457978
  min_normal_force_mg: 0.1970526818987455
  max_friction_ratio: 0.50004761717138102
  swing_clearance_mid: 0.24292609090122616
  cost_of_transport: 0.14766775218374786
  torque_cost: 89.185060159072194
  zero_dynamics_eigenvalue: 0.32156693397875363
  impact_friction_ratio: 0.3165208603118127
  liftoff_velocity: 0.79057650982055228
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.6 m, height -0.15 m, degree 5, started from rabbit_0.60_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:07Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 89.1851
  max_constraint_violation: 9.5597e-06
  feasible: true
  evaluations: 459
  seconds: 0.0759516
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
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
  constraint.periodicity: 5.65236e-07
  constraint.eigenvalue: -0.578433
  constraint.phase_velocity: -23.0459
  constraint.torque_q31: -0.995903
  constraint.torque_q32: -0.996915
  constraint.torque_q41: -0.998969
  constraint.torque_q42: -0.969052
  constraint.normal_force: 2.78335e-06
  constraint.friction+: 9.5597e-06
  constraint.friction-: -0.170174
  constraint.torso: -0.87241
  constraint.reach: -0.4
  constraint.clearance: 3.07237e-07
  constraint.corner_previous_front: -0.165161
  constraint.corner_current_front: -3.52262
  constraint.clearance_mid: -3.85852
  constraint.swing_descent: -4.32503
  constraint.impact_friction+: -0.778456
  constraint.impact_friction-: -0.174926
  constraint.liftoff: -0.302816
  constraint.speed_min: -2.31351
