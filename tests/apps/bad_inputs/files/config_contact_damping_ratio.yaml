uncertainty: {contact: {damping_ratio: {min: -1, max: 2}}}
