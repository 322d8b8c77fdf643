format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.21251624409313924
  theta_minus: 0.26276008793580741
bezier:
  degree: 5
  coefficients:
    q31: [-0.27040727095617362, -0.15565922683131966, -0.27334465176846884, 0.55880053200289348, -0.19145874107945329, -0.1890715451105883]
    q32: [-0.1890715451105883, -0.20407977909120339, -0.68155224204834064, -0.54510583634183662, -0.53726634489862413, -0.27040727095617362]
    q41: [0.21462507555349664, 0.032479121684111073, 9.8940851730777756e-14, 0.21170297511738545, 0.85265501610084393, 1.0025062879202193]
    q42: [1.0025062879202193, 1.056328387386847, 1.2537032224968947, 1.8, 0.62780946368898982, 0.21462507555349664]
properties:
  dtheta_plus: 0.67021910747342439
  step_length: 0.35000000000000003
  step_height: -0.10000000000000001
  step_duration: 1.1666655645295601
  speed: 0.30000028340695234
  max_abs_torque: 55.293002665511089
  min_normal_force_mg: 0.79988132330532857
  max_friction_ratio: 0.50000002634327112
  swing_clearance_mid: 0.14638906808744828
  cost_of_transport: 0.40154545427304617
  torque_cost: 2156.8556350771714
  zero_dynamics_eigenvalue: 0.52985227230067522
  impact_friction_ratio: 0.11087493907005952
  liftoff_velocity: 0.3436729944420488
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.35 m, height -0.1 m, degree 5, started from rabbit_0.35_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:24Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2156.85
  max_constraint_violation: 3.3059e-06
  feasible: true
  evaluations: 918
  seconds: 0.224971
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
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
  constraint.periodicity: -2.6352e-06
  constraint.eigenvalue: -0.370148
  constraint.phase_velocity: -0.403085
  constraint.torque_q31: -0.864118
  constraint.torque_q32: -0.968842
  constraint.torque_q41: -0.879247
  constraint.torque_q42: -0.992254
  constraint.normal_force: -0.600679
  constraint.friction+: 6.99494e-07
  constraint.friction-: -0.351858
  constraint.torso: -0.696441
  constraint.contact_pull: 3.3059e-06
  constraint.reach: -0.4
  constraint.clearance: 4.03746e-09
  constraint.corner_previous_front: 3.33209e-08
  constraint.corner_current_front: -2.51133
  constraint.clearance_mid: -1.92778
  constraint.swing_descent: -6.94565
  constraint.touchdown_forward: 3.42931e-08
  constraint.impact_friction+: -0.607154
  constraint.impact_friction-: -0.386755
  constraint.liftoff: -0.278638
  constraint.speed_min: -2.24399e-05
