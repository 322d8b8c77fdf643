format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.58029367671134691
  theta_minus: 0.073901941890382961
bezier:
  degree: 5
  coefficients:
    q31: [-1.3719048980038189, -2.2226123824188697, -0.74162761658664844, 0.37499559503381552, 0.2056938784419074, -0.30589813095158386]
    q32: [-0.30589813095158386, -1.1455478912822661, 1.3493993495806607, -1.4999999836115279, -1.4999999999859157, -1.3719048980038189]
    q41: [0.94023339893213642, 1.1585090786526206, 2.6529776639416802e-12, 2.2814181099839459e-12, 2.7902159749348954e-12, 0.1166111020311261]
    q42: [0.1166111020311261, 0.30066523563807512, 1.8, 1.8, 1.7999999999982659, 0.94023339893213642]
properties:
  dtheta_plus: 0
  step_length: 0.44999999999999996
  step_height: 0.20000000000000001
  step_duration: 654195.61860172765
  speed: 6.8786764570790965e-07
  max_abs_torque: 181.38546746630976
  min_normal_force_mg: 0.3472606006112588
  max_friction_ratio: 1.9899745677630687
  swing_clearance_mid: 0.2171371281784801
  cost_of_transport: 1.8587895194591733
  torque_cost: 14135358393.064699
  zero_dynamics_eigenvalue: 0.4772281191738425
  impact_friction_ratio: 0.13412016209106908
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.45 m, height 0.2 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:41Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.26278e+10
  max_constraint_violation: 293.5
  feasible: false
  evaluations: 879
  seconds: 0.174615
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.45
  settings.step_height: 0.2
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
  constraint.periodicity: -1.19177
  constraint.eigenvalue: -0.422772
  constraint.phase_velocity: 293.5
  constraint.torque_q31: 0.384871
  constraint.torque_q32: -0.350561
  constraint.torque_q41: -0.588625
  constraint.torque_q42: -0.975447
  constraint.normal_force: -0.152134
  constraint.friction+: -0.532499
  constraint.friction-: 0.581794
  constraint.torso: 0.0953526
  constraint.reach: -0.4
  constraint.clearance: 0.250376
  constraint.corner_current_back: -4.52633
  constraint.corner_target_near: -1.41332
  constraint.clearance_mid: -3.34274
  constraint.swing_descent: -18.1925
  constraint.impact_friction+: -0.628493
  constraint.impact_friction-: -0.362633
  constraint.liftoff: -0.172305
  constraint.speed_min: 0.999997
