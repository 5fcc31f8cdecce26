from setuptools import find_packages, setup

package_name = "exo_bag"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
    ],
    install_requires=["setuptools"],
    zip_safe=True,
    maintainer="exo graph team",
    maintainer_email="exo-graph@example.com",
    description="Bags: rosbag2 (MCAP/SQLite3) reading and writing without ROS, the recorder and replay nodes, offline re-estimation (exo reestimate) and the study's NE/WE effort analysis (exo analyze).",
    license="BSD-3-Clause",
    entry_points={
        "console_scripts": [
            "bag_recorder = exo_bag.nodes.bag_recorder:main",
            "bag_replay = exo_bag.nodes.bag_replay:main",
        ],
    },
)
