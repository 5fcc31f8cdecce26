from setuptools import find_packages, setup

package_name = "exo_control"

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
    description="Exoskeleton models (PAEXO, PAM, SEES, cam) and their support-wrench injection, W-EXOS assistance, overhead pointing and Flight Simulator games.",
    license="BSD-3-Clause",
    entry_points={
        "console_scripts": [
            "exo_injection = exo_control.nodes.exo_injection:main",
            "paexo_injection = exo_control.nodes.paexo_injection:main",
            "game_targets = exo_control.nodes.game_targets:main",
            "wexos_assistance = exo_control.nodes.wexos_assistance:main",
            "flight_game = exo_control.nodes.flight_game:main",
        ],
    },
)
