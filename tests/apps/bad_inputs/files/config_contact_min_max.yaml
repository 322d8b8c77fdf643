uncertainty: {contact: {time_constant: {min: 0.02, max: 0.002}}}
