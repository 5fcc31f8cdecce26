"""Thin ROS 2 node wrappers (the only modules that import rclpy)."""
