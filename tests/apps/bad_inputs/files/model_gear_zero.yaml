name: r
gravity: 9.81
links:
  torso: {mass: 12, length: 0.63, inertia: 1.33, com: 0.24}
  femur: {mass: 6.8, length: 0.4, inertia: 0.47, com: 0.11}
  tibia: {mass: 3.2, length: 0.4, inertia: 0.2, com: 0.24}
actuators: {gear_ratio: 0, rotor_inertia: 3.32e-4}
