from setuptools import find_packages, setup

package_name = "exo_sim_bridge"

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
    description="Simulated subject and exoskeletons with MuJoCo ground truth: the sim_human and sim_wexos nodes, offline simulated sessions.",
    license="BSD-3-Clause",
    entry_points={
        "console_scripts": [
            "sim_human = exo_sim_bridge.nodes.sim_human:main",
            "sim_wexos = exo_sim_bridge.nodes.sim_wexos:main",
        ],
    },
)
