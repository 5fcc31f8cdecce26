from glob import glob

from setuptools import find_packages, setup

package_name = "exo_viz"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
        ("share/" + package_name + "/foxglove", glob("foxglove/*.json")),
    ],
    install_requires=["setuptools"],
    zip_safe=True,
    maintainer="exo graph team",
    maintainer_email="exo-graph@example.com",
    description="The subject seen by ROS tools and in a browser: /robot_description, /tf and effort markers "
                "(human_viz), and exo view, the live web page.",
    license="BSD-3-Clause",
    entry_points={
        "console_scripts": [
            "human_viz = exo_viz.nodes.human_viz:main",
        ],
    },
)
