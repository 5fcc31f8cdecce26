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
    description="Simulated subject with MuJoCo ground truth, bags, analysis and the exo command-line tools.",
    license="BSD-3-Clause",
    entry_points={
        "console_scripts": [
            "exo = exo_sim_bridge.cli:main",
            "sim_human = exo_sim_bridge.nodes.sim_human:main",
            "sim_wexos = exo_sim_bridge.nodes.sim_wexos:main",
            "bag_recorder = exo_sim_bridge.nodes.bag_recorder:main",
            "bag_replay = exo_sim_bridge.nodes.bag_replay:main",
            "fake_imu_publisher = exo_sim_bridge.nodes.fake_imu_publisher:main",
            "rate_listener = exo_sim_bridge.nodes.rate_listener:main",
        ],
    },
)
