"""exo_viz: the subject seen by ROS tools and in a browser.

- `scene/`: ROS-free cores: every link's transform from a human state (Pinocchio forward
  kinematics of the estimator's model), the per-joint effort spheres (seed 003 Fig. 11), the force
  arrows, the NE reference of the WE "change" mode;
- `convert.py`: their messages (tf2_msgs/TFMessage, visualization_msgs/MarkerArray) through the
  message kits of `exo_estimation.convert`;
- `nodes/human_viz.py`: the graph node publishing /robot_description, /tf and the markers;
- `view/`: `exo view`, the live (or bag replay) web page, served with viser.
"""
