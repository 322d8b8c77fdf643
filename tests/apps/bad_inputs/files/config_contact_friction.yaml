uncertainty: {contact: {friction: {min: 0, max: 1.2}}}
