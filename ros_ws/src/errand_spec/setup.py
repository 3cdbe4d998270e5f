from setuptools import setup

package_name = "errand_spec"

setup(
    name=package_name,
    version="0.1.0",
    packages=[package_name],
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
    ],
    install_requires=[],
    zip_safe=True,
    maintainer="errand developers",
    maintainer_email="errand@example.com",
    description="What office_sim and errand share: ranged fields, command and event codes.",
    license="Apache-2.0",
)
