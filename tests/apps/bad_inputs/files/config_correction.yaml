controller: {post_impact_correction: 3}
