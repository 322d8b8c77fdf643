format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.41390384016526383
  theta_minus: 0.3339077611192654
bezier:
  degree: 5
  coefficients:
    q31: [-1.2388224199383455, -1.8861170377655285, -0.5950435855489542, 0.28363873078755952, 0.16829279931770375, -0.058930053177731034]
    q32: [-0.058930053177731034, -0.56091089160429286, 1.3759140901735789, -1.4146282291528953, -1.5, -1.2388224199383455]
    q41: [0.92519651806631686, 1.3218104802685136, 4.4398849585419576e-19, 0, 0, 0.061034987114146337]
    q42: [0.061034987114146337, 0.19048033203488979, 1.8, 0.73094480904642412, 1.8, 0.92519651806631686]
properties:
  dtheta_plus: 0.62261850877435299
  step_length: 0.54999999999999982
  step_height: 0.10000000000000001
  step_duration: 1.4277400583898316
  speed: 0.38522418473029019
  max_abs_torque: 114.04693856822703
  min_normal_force_mg: 1.1953042042914548
  max_friction_ratio: 0.38039053818938701
  swing_clearance_mid: 0.18275908671487828
  cost_of_transport: 0.65298194942511556
  torque_cost: 8318.6045284337615
  zero_dynamics_eigenvalue: 0.46597057173610024
  impact_friction_ratio: 0.069652662763827797
  liftoff_velocity: 0.091604497579626715
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.55 m, height 0.1 m, degree 5, started from rabbit_0.55_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:26Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8318.6
  max_constraint_violation: 3.49714e-06
  feasible: true
  evaluations: 5232
  seconds: 0.851492
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.1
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
  constraint.periodicity: -3.49714e-06
  constraint.eigenvalue: -0.434029
  constraint.phase_velocity: -0.989846
  constraint.torque_q31: -0.671805
  constraint.torque_q32: -0.790015
  constraint.torque_q41: -0.422585
  constraint.torque_q42: -0.970543
  constraint.normal_force: -0.995304
  constraint.friction+: -0.222896
  constraint.friction-: -0.252277
  constraint.torso: 1.60313e-08
  constraint.reach: -0.4
  constraint.clearance: -1.38774e-09
  constraint.corner_current_back: -2.48721
  constraint.corner_target_near: -1.49684
  constraint.clearance_mid: -2.65518
  constraint.swing_descent: -14.5009
  constraint.impact_friction+: -0.568276
  constraint.impact_friction-: -0.429307
  constraint.liftoff: -0.103509
  constraint.speed_min: -0.284141
