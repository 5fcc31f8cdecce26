from setuptools import find_packages, setup

package_name = "exo_runtime"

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
    description="How every exo graph node process runs: the shared node runner (init, spin, clean stop on Ctrl-C/SIGTERM, start-up errors), the nodes' /diagnostics message, and the ROS domain reservation of tests and benchmarks.",
    license="BSD-3-Clause",
)
