from setuptools import find_packages, setup

package_name = "errand_ros"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(include=[package_name, package_name + ".*"]),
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
            "sim_node = errand_ros.entry:sim_node",
            "observation_node = errand_ros.entry:observation_node",
            "tracker_node = errand_ros.entry:tracker_node",
            "recorder_node = errand_ros.entry:recorder_node",
            "player_node = errand_ros.entry:player_node",
            "rerun_node = errand_ros.entry:rerun_node",
            "foxglove_node = errand_ros.entry:foxglove_node",
            "task_queue_node = errand_ros.entry:task_queue_node",
            "policy_node = errand_ros.entry:policy_node",
            "nav2_adapter_node = errand_ros.entry:nav2_adapter_node",
            "errand = errand_ros.command_line.errand_command:main",
        ],
    },
)
