from setuptools import setup

package_name = "errand_ros"

setup(
    name=package_name,
    version="0.1.0",
    packages=[package_name],
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
    ],
    install_requires=["setuptools"],
    zip_safe=True,
    maintainer="errand developers",
    maintainer_email="errand@example.com",
    description="Thin rclpy nodes of the errand graph.",
    license="Apache-2.0",
    entry_points={
        "console_scripts": [
            "sim_node = errand_ros.sim_node:main",
            "observation_node = errand_ros.observation_node:main",
            "tracker_node = errand_ros.tracker_node:main",
            "recorder_node = errand_ros.recorder_node:main",
            "player_node = errand_ros.player_node:main",
            "rerun_node = errand_ros.rerun_node:main",
            "task_queue_node = errand_ros.task_queue_node:main",
            "policy_node = errand_ros.policy_node:main",
            "errand = errand_ros.cli:main",
        ],
    },
)
