"""The virtual multi-subject NE/WE study (``exo study``): subjects drawn from seed 003's
participants, the full protocol simulated per subject and device, estimated offline through the
live graph's cores, sessions as Dask tasks, Table I / Fig. 9-11 / ANOVA per device in a report."""
