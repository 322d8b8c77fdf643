format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.40857226416873038
  theta_minus: 0.43291101700767914
bezier:
  degree: 5
  coefficients:
    q31: [-0.99360737251055564, -1.3274648870756371, -0.27840161301859934, 0.25954323610872732, -0.21701997789407665, -0.0098975621660837843]
    q32: [-0.0098975621660837843, -0.32175344590913796, 0.34238584451584797, 0.13340549795553508, -1.4372785791550418, -0.99360737251055564]
    q41: [0.2948245221335144, 0.61268142370336864, 5.0027883447207114e-21, 6.8821426964411903e-22, 0.0046886717498216901, 0.010371463797389863]
    q42: [0.010371463797389863, 0.23365217779171951, 1.0460891100830956, 0.75290705997289509, 1.4594411495357806, 0.2948245221335144]
properties:
  dtheta_plus: 0.85234954773009231
  step_length: 0.64999999999999991
  step_duration: 1.2993735290978159
  speed: 0.50024106651711575
  max_abs_torque: 102.23259231385828
  min_normal_force_mg: 0.34142158795908512
  max_friction_ratio: 0.49999998466170947
  swing_clearance_mid: 0.15666138132421878
  cost_of_transport: 0.24559967269999852
  torque_cost: 1685.8437551242148
  zero_dynamics_eigenvalue: 0.43349628982545724
  impact_friction_ratio: 0.4983978762750042
  liftoff_velocity: 0.42638303710702291
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.65 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:17Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1685.84
  max_constraint_violation: 1.47852e-06
  feasible: true
  evaluations: 1938
  seconds: 0.488608
  nlopt_status: 3
  settings.step_length: 0.65
  settings.speed: free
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
  constraint.periodicity: -1.47852e-06
  constraint.eigenvalue: -0.466504
  constraint.phase_velocity: -2.17852
  constraint.torque_q31: -0.833273
  constraint.torque_q32: -0.535488
  constraint.torque_q41: -0.993885
  constraint.torque_q42: -0.985636
  constraint.normal_force: -0.141421
  constraint.friction+: 3.5507e-10
  constraint.friction-: -0.341421
  constraint.torso: -0.115948
  constraint.clearance: -0.0826267
  constraint.clearance_mid: -2.13323
  constraint.swing_descent: -2.71945
  constraint.impact_friction+: -0.893566
  constraint.impact_friction-: -0.0014339
  constraint.liftoff: -0.227653
  constraint.speed_min: -0.667486
