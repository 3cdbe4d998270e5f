<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>errand_spec</name>
  <version>0.1.0</version>
  <description>Dataclass fields that carry their range and description, shared by office_sim and errand (standard library only).</description>
  <maintainer email="errand@example.com">errand developers</maintainer>
  <license>Apache-2.0</license>
  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
