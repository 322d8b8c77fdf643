format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.35630100808028076
  theta_minus: 0.2970679065287421
bezier:
  degree: 5
  coefficients:
    q31: [-1.0465751321821446, -1.2273584858498809, -0.61883372763586597, 0.50211100178762036, -0.13630418421589566, -0.1179499569849769]
    q32: [-0.1179499569849769, -0.33988680407336042, -0.5109617847984127, -0.63616727168055442, -1.5, -1.0465751321821446]
    q41: [0.61524451105369593, 0.73029269330128821, 2.4245983780165916e-17, 3.1150187605974424e-16, 5.6158708185542457e-17, 0.064731989877406249]
    q42: [0.064731989877406249, 0.2285855879798315, 1.7999999999999998, 1.8, 1.7999999999999994, 0.61524451105369593]
properties:
  dtheta_plus: 0.78050555965744683
  step_length: 0.49999999999999983
  step_height: 0.050000000000000003
  step_duration: 1.2299953852757137
  speed: 0.406505590171723
  max_abs_torque: 47.720669992273749
  min_normal_force_mg: 0.67057428978444922
  max_friction_ratio: 0.46263562475130965
  swing_clearance_mid: 0.21930371806755031
  cost_of_transport: 0.27235739255167207
  torque_cost: 1428.7553391090687
  zero_dynamics_eigenvalue: 0.49247209496965932
  impact_friction_ratio: 0.29045478546157438
  liftoff_velocity: 0.30094748934715132
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.5 m, height 0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:21Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1428.75
  max_constraint_violation: 3.32222e-06
  feasible: true
  evaluations: 716
  seconds: 0.112832
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -3.32222e-06
  constraint.eigenvalue: -0.407528
  constraint.phase_velocity: -1.76849
  constraint.torque_q31: -0.898787
  constraint.torque_q32: -0.963874
  constraint.torque_q41: -0.932913
  constraint.torque_q42: -0.982781
  constraint.normal_force: -0.470573
  constraint.friction+: -0.0250551
  constraint.friction-: -0.332648
  constraint.torso: -0.199228
  constraint.reach: -0.4
  constraint.clearance: -1.215e-07
  constraint.corner_current_back: -4.27042
  constraint.corner_target_near: -5.99115e-08
  constraint.clearance_mid: -3.38607
  constraint.swing_descent: -10.4925
  constraint.impact_friction+: -0.759083
  constraint.impact_friction-: -0.201229
  constraint.liftoff: -0.254092
  constraint.speed_min: -0.355054
