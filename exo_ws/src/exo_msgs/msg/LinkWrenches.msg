# A set of named external wrenches for one instant: shoe wrenches (per foot and per sensor),
# PAEXO forces, or the estimator's external wrench estimates.

std_msgs/Header header
string source                            # "shoes", "shoe_sensors", "paexo", "estimate", "ground_truth"
exo_msgs/LinkWrench[] wrenches
