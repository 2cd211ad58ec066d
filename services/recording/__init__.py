"""Recording: MCAP episodes, labels, quality statistics and rating, reports, training sets."""
