"""Sensor ingestion (seed 003 §III-A): Xsens MVN network stream and MVNX files, IIT ftShoes.

No ROS imports here: the nodes in `exo_estimation.nodes` adapt these to topics.
"""
