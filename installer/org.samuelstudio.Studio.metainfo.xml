<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.samuelstudio.Studio</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>MIT</project_license>
  <name>Samuel Studio</name>
  <summary>Learn robot behaviours with SAMUEL's genetic algorithm</summary>
  <developer_name>The Samuel Studio developers</developer_name>
  <description>
    <p>
      Samuel Studio re-implements SAMUEL, the learning system with which Schultz and
      Grefenstette taught a Nomad 200 robot to cross a room of random boxes: a population of
      stimulus-response rule sets evolves, by a genetic algorithm, in a simulation of the robot,
      and the best rule set is then run on a real robot.
    </p>
    <ul>
      <li>A live top-down view of the robot, its sonar and infrared sensors and its path</li>
      <li>Learning curves like the paper's Figure 2 while generations evolve</li>
      <li>A rule-set editor for the seeds of the initial population, with a test drive</li>
      <li>The learner's instruments: what each operator made and what it did</li>
      <li>A robot panel that deploys the champion over rosbridge with a click</li>
      <li>The samuel command line for headless runs, tests and benchmarks</li>
    </ul>
  </description>
  <launchable type="desktop-id">org.samuelstudio.Studio.desktop</launchable>
  <provides>
    <binary>samuel-studio</binary>
    <binary>samuel</binary>
    <binary>samuel-robotd</binary>
    <mediatype>text/x-samuel-rules</mediatype>
    <mediatype>application/x-samuel-experiment+json</mediatype>
  </provides>
  <categories>
    <category>Science</category>
    <category>Education</category>
  </categories>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-15">
      <description>
        <p>First packaged release.</p>
      </description>
    </release>
  </releases>
</component>
