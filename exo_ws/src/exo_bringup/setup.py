from glob import glob

from setuptools import find_packages, setup

package_name = "exo_bringup"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
        ("share/" + package_name + "/profiles", glob("profiles/*.yaml") + ["profiles/README.md"]),
        ("share/" + package_name + "/profiles/params", glob("profiles/params/*.yaml")),
    ],
    install_requires=["setuptools"],
    zip_safe=True,
    maintainer="exo graph team",
    maintainer_email="exo-graph@example.com",
    description="Bring-up of the exo graph: launch profiles and their parameter files, the launcher, the exo command (launch, topics, echo and the other tools' entry points) and the simulated overhead demo.",
    license="BSD-3-Clause",
    entry_points={
        "console_scripts": [
            "exo = exo_bringup.cli:main",
            "fake_imu_publisher = exo_bringup.nodes.fake_imu_publisher:main",
            "rate_listener = exo_bringup.nodes.rate_listener:main",
            "compose = exo_bringup.nodes.compose:main",
        ],
    },
)
