<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>fr.univ_evry.mathsynth</id>
  <metadata_license>CC0-1.0</metadata_license>
  <name>mathsynth</name>
  <summary>OpenGL demos for the mathematics of image synthesis</summary>
  <summary xml:lang="fr">Démos OpenGL des mathématiques pour la synthèse d'images</summary>
  <description>
    <p>
      One program per chapter of the course: homogeneous coordinates, transformations,
      projections, rotations (Euler angles, axis-angle, quaternions), the illumination
      model and shading. Each has sliders bound to its parameters, the live mathematics
      in a panel, and the lecture's steps as presets, in French and English.
    </p>
    <p xml:lang="fr">
      Un programme par chapitre du cours : coordonnées homogènes, transformations,
      projections, rotations (angles d'Euler, axe-angle, quaternions), calcul
      d'illumination et interpolation de couleurs. Chacun a des curseurs liés à ses
      paramètres, les mathématiques en direct dans un panneau et les étapes du cours en
      préréglages, en français et en anglais.
    </p>
    <p>
      The students' exercises come with it: mathsynth-check copies the stubs into
      ~/mathsynth-exercises and tells whether each formula is right.
    </p>
    <p xml:lang="fr">
      Les exercices des étudiants sont fournis : mathsynth-check copie les énoncés dans
      ~/mathsynth-exercises et dit si chaque formule est juste.
    </p>
  </description>
  <launchable type="desktop-id">fr.univ_evry.mathsynth.desktop</launchable>
  <categories>
    <category>Education</category>
    <category>Science</category>
    <category>Math</category>
  </categories>
  <provides>
    <binary>mathsynth</binary>
    <binary>mathsynth-homogeneous</binary>
    <binary>mathsynth-transforms</binary>
    <binary>mathsynth-projections</binary>
    <binary>mathsynth-rotations</binary>
    <binary>mathsynth-lighting</binary>
    <binary>mathsynth-shading</binary>
    <binary>mathsynth-check</binary>
    <binary>mathsynth-grade</binary>
  </provides>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-20"/>
  </releases>
</component>
