format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27655416394414833
  theta_minus: 0.14607581978439088
bezier:
  degree: 5
  coefficients:
    q31: [-1.1893247681391681, -1.9559837517773286, -0.37256846487209622, -0.69701703578820384, -0.035705156514494213, -0.5053295890828311]
    q32: [-0.5053295890828311, -1.4912057144376976, 0.19445830599450334, -1.5, -1.5, -1.1893247681391681]
    q41: [1.0703497035682501, 1.5538342147409145, 0, 0.76513257271439206, 2.0000000000000105e-06, 0.54761931291265431]
    q42: [0.54761931291265431, 1.5342138104675638, 1.8, 1.7870689768292709, 1.8, 1.0703497035682501]
properties:
  dtheta_plus: 0.24826500617021147
  step_length: 0.29999999999999982
  step_height: 0.10000000000000001
  step_duration: 0.99998934921105032
  speed: 0.30000319527071689
  max_abs_torque: 76.950985972268285
  min_normal_force_mg: 0.4304444782288438
  max_friction_ratio: 0.17996569764697692
  swing_clearance_mid: 0.26130494626173606
  cost_of_transport: 1.0395275118056677
  torque_cost: 9970.7085647675431
  zero_dynamics_eigenvalue: 0.40625867665878701
  impact_friction_ratio: 0.21991029391462116
  liftoff_velocity: 0.11653314914725388
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.3 m, height 0.1 m, degree 5, started from rabbit_0.30_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:13Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 9970.66
  max_constraint_violation: 3.62052e-06
  feasible: true
  evaluations: 2644
  seconds: 0.426668
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: 3.62052e-06
  constraint.eigenvalue: -0.493741
  constraint.phase_velocity: -0.540878
  constraint.torque_q31: -0.812705
  constraint.torque_q32: -0.966694
  constraint.torque_q41: -0.73878
  constraint.torque_q42: -0.996415
  constraint.normal_force: -0.230446
  constraint.friction+: -0.287317
  constraint.friction-: -0.143129
  constraint.torso: 9.11848e-09
  constraint.reach: -0.287785
  constraint.clearance: 1.07379e-06
  constraint.corner_current_back: -4.69762
  constraint.corner_target_near: -1.81945
  constraint.clearance_mid: -4.2261
  constraint.swing_descent: -29.0222
  constraint.impact_friction+: -0.273553
  constraint.impact_friction-: -0.70311
  constraint.liftoff: -0.245174
  constraint.speed_min: 1.83288e-06
