format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33712242700948086
  theta_minus: 0.24781522867181346
bezier:
  degree: 5
  coefficients:
    q31: [-0.96334041305797191, -1.0607533916670202, -0.41739009823120471, 0.3362126638972458, -0.19156966968244377, -0.1421575470214605]
    q32: [-0.1421575470214605, -0.33524485288807371, -0.12870684337507043, -0.7397740174459958, -1.5, -0.96334041305797191]
    q41: [0.56856973833166691, 0.61469922101254193, 7.1038747462086847e-17, 0, 2.8220596703671524e-16, 0.096079317621232632]
    q42: [0.096079317621232632, 0.30152107592496863, 1.7999999999999992, 1.8, 1.8, 0.56856973833166691]
properties:
  dtheta_plus: 0.71309358287791946
  step_length: 0.45000000000000001
  step_height: 0.050000000000000003
  step_duration: 1.2862078346616905
  speed: 0.34986569656401051
  max_abs_torque: 58.078304012007813
  min_normal_force_mg: 0.94257534819065592
  max_friction_ratio: 0.37027663660756011
  swing_clearance_mid: 0.23139999943787753
  cost_of_transport: 0.34630346975167914
  torque_cost: 2194.7397683508152
  zero_dynamics_eigenvalue: 0.56354204105525385
  impact_friction_ratio: 0.26919096233683049
  liftoff_velocity: 0.29530439528232533
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.45 m, height 0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:27Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2194.74
  max_constraint_violation: 2.50175e-06
  feasible: true
  evaluations: 1667
  seconds: 0.287317
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.05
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
  constraint.periodicity: -2.50175e-06
  constraint.eigenvalue: -0.336458
  constraint.phase_velocity: -0.548221
  constraint.torque_q31: -0.852998
  constraint.torque_q32: -0.925903
  constraint.torque_q41: -0.898654
  constraint.torque_q42: -0.978144
  constraint.normal_force: -0.742574
  constraint.friction+: -0.122273
  constraint.friction-: -0.422318
  constraint.torso: -0.334743
  constraint.reach: -0.4
  constraint.clearance: -3.5595e-10
  constraint.corner_current_back: -4.34223
  constraint.corner_target_near: -0.00165016
  constraint.clearance_mid: -3.628
  constraint.swing_descent: -10.9651
  constraint.impact_friction+: -0.74275
  constraint.impact_friction-: -0.222875
  constraint.liftoff: -0.266598
  constraint.speed_min: -0.166246
