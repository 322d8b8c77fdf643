format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.4216555764698966
  theta_minus: 0.4232425503564855
bezier:
  degree: 5
  coefficients:
    q31: [-0.89592729050298403, -0.82452221651151036, -0.28595524674808431, -0.16500800262300086, -0.60800014089577381, -0.045786917426759055]
    q32: [-0.045786917426759055, 0.40831876023456609, 0.46199954832223511, -0.80073127063310423, -1.483480181718811, -0.89592729050298403]
    q41: [0.27574051969865915, 0.48518593775336982, 0, 2.8587361969832636e-21, 0.67901421309522214, 0.26525602719897323]
    q42: [0.26525602719897323, -0.37111121756417131, 0.82181712473313528, 0.94841704226473744, 1.3056736742073769, 0.27574051969865915]
properties:
  dtheta_plus: 1.4021887726695026
  step_length: 0.64999999999999991
  step_duration: 0.99300663473501571
  speed: 0.65457770095710666
  max_abs_torque: 91.474570493181801
  min_normal_force_mg: 0.85779748790142718
  max_friction_ratio: 0.43294876052594078
  swing_clearance_mid: 0.092307718076756862
  cost_of_transport: 0.34409981717176091
  torque_cost: 1725.5686832711317
  zero_dynamics_eigenvalue: 0.59865739298814924
  impact_friction_ratio: 0.4999982315024431
  liftoff_velocity: 0.4609170092536653
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.65 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:00Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1725.56
  max_constraint_violation: 4.2339e-06
  feasible: true
  evaluations: 4388
  seconds: 0.695747
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -4.2339e-06
  constraint.eigenvalue: -0.301343
  constraint.phase_velocity: -5.37014
  constraint.torque_q31: -0.628103
  constraint.torque_q32: -0.776809
  constraint.torque_q41: -0.940866
  constraint.torque_q42: -0.920893
  constraint.normal_force: -0.657794
  constraint.friction+: -0.0575166
  constraint.friction-: -0.267845
  constraint.torso: -0.343894
  constraint.reach: -0.4
  constraint.clearance: -0.0456878
  constraint.clearance_mid: -0.846154
  constraint.swing_descent: -1.94969
  constraint.impact_friction+: -0.894426
  constraint.impact_friction-: -1.58179e-06
  constraint.liftoff: -0.187815
  constraint.speed_min: -1.18197
