from glob import glob

from setuptools import find_packages, setup

package_name = "exo_description"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
        ("share/" + package_name + "/urdf", sorted(glob("urdf/*.urdf")) + ["urdf/subjects.yaml"]),
    ],
    install_requires=["setuptools"],
    zip_safe=True,
    maintainer="exo graph team",
    maintainer_email="exo-graph@example.com",
    description="The project's own 48-DoF human subjects (URDF, generated from anthropometrics with the 17 Xsens IMUs, the shoe F/T sensor frames and the hand CoM frames), found through the ament index (package://exo_description/urdf/...).",
    license="BSD-3-Clause",
)
