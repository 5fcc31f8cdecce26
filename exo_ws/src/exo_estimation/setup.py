from setuptools import find_packages, setup

package_name = "exo_estimation"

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
    description="Human model, sensor ingestion, human state and the SoT MAP joint-torque estimator.",
    license="BSD-3-Clause",
    entry_points={
        "console_scripts": [
            "xsens_ingest = exo_estimation.nodes.xsens_ingest:main",
            "insole_ingest = exo_estimation.nodes.insole_ingest:main",
            "human_state = exo_estimation.nodes.human_state:main",
            "torque_estimator = exo_estimation.nodes.torque_estimator:main",
            "fake_mvn_sender = exo_estimation.ingest.fake_mvn:main",
            "fake_shoe_sender = exo_estimation.ingest.shoe_stream:main",
        ],
    },
)
