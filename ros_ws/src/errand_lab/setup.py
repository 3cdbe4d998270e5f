from setuptools import find_packages, setup

package_name = "errand_lab"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
    ],
    install_requires=["numpy", "PyYAML", "tqdm", "matplotlib", "threadpoolctl"],
    zip_safe=True,
    maintainer="errand developers",
    maintainer_email="errand@example.com",
    description="errand's headless experiments (no rclpy): episodes, trainers, fan-out, benches.",
    license="Apache-2.0",
)
