from setuptools import find_packages, setup

package_name = "errand"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
    ],
    install_requires=["errand_spec", "numpy", "scipy", "PyYAML"],
    zip_safe=True,
    maintainer="errand developers",
    maintainer_email="errand@example.com",
    description="errand's core library (no rclpy): observation model, tracking, policy, rewards.",
    license="Apache-2.0",
)
