format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25044167664653749
  theta_minus: 0.25571104897659747
bezier:
  degree: 5
  coefficients:
    q31: [-0.40151520273825808, -0.27687430443017602, -0.088692142121035586, 0.12247706581685354, 0.00028805478539642969, 0.12986494998216713]
    q32: [0.12986494998216713, 0.17295415630659383, -0.23714423135408949, -0.7665991213631661, -0.66906287925276386, -0.40151520273825808]
    q41: [0.13315603345981877, 0.1339051395958803, 0, 0, 0, 0.082701179265238178]
    q42: [0.082701179265238178, 0.2247146948172011, 1.7080183673944733, 1.0111507810835276, 0.32403519453696844, 0.13315603345981877]
properties:
  dtheta_plus: 0.90350030793976899
  step_length: 0.40000000000000002
  step_duration: 1.1434310555731777
  speed: 0.34982432744883646
  max_abs_torque: 43.761229575879788
  min_normal_force_mg: 0.85664319937116951
  max_friction_ratio: 0.48767105479322581
  swing_clearance_mid: 0.09073075563051114
  cost_of_transport: 0.13201701296928406
  torque_cost: 446.85889235646829
  zero_dynamics_eigenvalue: 0.6996572293446236
  impact_friction_ratio: 0.18397488543527366
  liftoff_velocity: 0.36180143506728696
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.4 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:27Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 446.858
  max_constraint_violation: 4.86453e-06
  feasible: true
  evaluations: 513
  seconds: 0.136847
  nlopt_status: 3
  settings.step_length: 0.4
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: -1.51144e-06
  constraint.eigenvalue: -0.200343
  constraint.phase_velocity: -0.417704
  constraint.torque_q31: -0.914886
  constraint.torque_q32: -0.979535
  constraint.torque_q41: -0.976816
  constraint.torque_q42: -0.990507
  constraint.normal_force: -0.656642
  constraint.friction+: -0.0105603
  constraint.friction-: -0.379354
  constraint.torso: -0.838979
  constraint.contact_pull: 4.86453e-06
  constraint.reach: -0.4
  constraint.clearance: 3.11591e-09
  constraint.clearance_mid: -0.814615
  constraint.swing_descent: -3.6399
  constraint.touchdown_forward: -9.57899e-08
  constraint.impact_friction+: -0.672686
  constraint.impact_friction-: -0.310809
  constraint.liftoff: -0.295267
  constraint.speed_min: -0.166098
