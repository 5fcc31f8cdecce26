"""Graph tools: what `ros2 launch` / `ros2 topic` would do, rebuilt for a registry-only ROS 2.

ROS-free core (testable without processes or a ROS graph):
  errors.py        named errors (ProfileError, ExecutableNotFound, ParamsFileError, ...)
  profile.py       the launch profile YAML -> validated NodeSpec list
  executables.py   finding `<prefix>/lib/<package>/<executable>` in the install trees
  ros_args.py      building the `--ros-args` command line, override params files
  launch_plan.py   profile -> the exact processes to start (argv, environment, flags)
  supervisor.py    running the node processes: output prefixing, signals, stop timeout
  rate.py          message-rate measurement
  msg_text.py      message -> YAML text by introspection (`get_fields_and_field_types`)
  msg_types.py     "pkg/msg/Name" <-> message class (importlib only)
  synthetic_imu.py the demo's synthetic IMU motion (analytic)

Command-line tools (`exo launch`, `exo topics`, `exo echo`): launcher.py, topics.py, echo.py;
only graph_client.py, topics.py and echo.py import rclpy (they are graph clients by nature).
"""
