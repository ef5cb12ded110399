<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ko_KR" sourcelanguage="en">
  <context>
    <name>AppSettings</name>
    <message>
      <source>settings file {path} cannot be read; using defaults</source>
      <translation>설정 파일 {path}을(를) 읽을 수 없어 기본값을 씁니다</translation>
    </message>
    <message>
      <source>settings file {path} is not a Shading Lab settings file; using defaults</source>
      <translation>설정 파일 {path}은(는) Shading Lab의 설정 파일이 아니어서 기본값을 씁니다</translation>
    </message>
    <message>
      <source>settings file {path} is not a valid settings file; using defaults</source>
      <translation>설정 파일 {path}이(가) 올바른 설정 파일이 아니어서 기본값을 씁니다</translation>
    </message>
    <message>
      <source>settings: files/last_folder is not a folder; using the current folder</source>
      <translation>설정: files/last_folder가 폴더가 아니어서 현재 폴더를 씁니다</translation>
    </message>
    <message>
      <source>settings: files/recent is malformed; starting an empty list</source>
      <translation>설정: files/recent가 잘못되어 빈 목록으로 시작합니다</translation>
    </message>
    <message>
      <source>settings: the saved shading state is invalid ({why}); using the lecture's defaults</source>
      <translation>설정: 저장된 셰이딩 상태가 잘못되어 ({why}) 강의 기본값을 씁니다</translation>
    </message>
    <message>
      <source>settings: view/orbit_eye is malformed; the orbit camera starts at its fitted view</source>
      <translation>설정: view/orbit_eye가 잘못되어 궤도 카메라가 맞춘 시점에서 시작합니다</translation>
    </message>
    <message>
      <source>settings: window/geometry is malformed; using the default size</source>
      <translation>설정: window/geometry가 잘못되어 기본 크기를 씁니다</translation>
    </message>
    <message>
      <source>settings: {key} is unreadable; using the default</source>
      <translation>설정: {key}을(를) 읽을 수 없어 기본값을 씁니다</translation>
    </message>
  </context>
  <context>
    <name>ExportDialog</name>
    <message>
      <source>Browse...</source>
      <translation>찾아보기...</translation>
    </message>
    <message>
      <source>Export Screenshot</source>
      <translation>스크린샷 내보내기</translation>
    </message>
    <message>
      <source>Replace an existing file</source>
      <translation>있는 파일 덮어쓰기</translation>
    </message>
    <message>
      <source>file</source>
      <translation>파일</translation>
    </message>
    <message>
      <source>format</source>
      <translation>형식</translation>
    </message>
    <message>
      <source>no model is loaded</source>
      <translation>불러온 모델이 없습니다</translation>
    </message>
    <message>
      <source>scale</source>
      <translation>배율</translation>
    </message>
    <message>
      <source>size (pixels)</source>
      <translation>크기 (픽셀)</translation>
    </message>
    <message>
      <source>transparent background</source>
      <translation>투명 배경</translation>
    </message>
    <message>
      <source>{path} exists; tick 'Replace an existing file' to overwrite it</source>
      <translation>{path} 파일이 이미 있습니다. 덮어쓰려면 '있는 파일 덮어쓰기'를 선택하세요</translation>
    </message>
    <message>
      <source>{path}: folder {folder} does not exist</source>
      <translation>{path}: 폴더 {folder}가 없습니다</translation>
    </message>
    <message>
      <source>{path}: unknown image type '{ext}'; use {known}</source>
      <translation>{path}: 알 수 없는 이미지 형식 '{ext}'입니다. {known} 중 하나를 쓰세요</translation>
    </message>
    <message>
      <source>{path}: {format} has no transparency; choose PNG or TIFF</source>
      <translation>{path}: {format}은 투명도를 담지 못합니다. PNG나 TIFF를 고르세요</translation>
    </message>
  </context>
  <context>
    <name>FileErrors</name>
    <message>
      <source>A coordinate is not a finite number.</source>
      <translation>좌표가 유한한 수가 아닙니다.</translation>
    </message>
    <message>
      <source>A face has fewer than 3 corners.</source>
      <translation>꼭짓점이 3개보다 적은 면이 있습니다.</translation>
    </message>
    <message>
      <source>A face names a vertex that does not exist, or an index that is not a whole number.</source>
      <translation>면이 없는 정점을 가리키거나, 인덱스가 정수가 아닙니다.</translation>
    </message>
    <message>
      <source>A number was expected here.</source>
      <translation>여기에 숫자가 있어야 합니다.</translation>
    </message>
    <message>
      <source>Could not open {name}</source>
      <translation>파일을 열 수 없습니다: {name}</translation>
    </message>
    <message>
      <source>Line {line}, column {col}: {what}</source>
      <translation>{line}행 {col}열: {what}</translation>
    </message>
    <message>
      <source>Line {line}: {what}</source>
      <translation>{line}행: {what}</translation>
    </message>
    <message>
      <source>The file cannot be read: no permission, or not a regular file.</source>
      <translation>권한이 없거나 일반 파일이 아니어서 읽을 수 없습니다.</translation>
    </message>
    <message>
      <source>The file could not be read.</source>
      <translation>파일을 읽지 못했습니다.</translation>
    </message>
    <message>
      <source>The file holds binary data where text was expected.</source>
      <translation>텍스트가 있어야 할 곳에 이진 데이터가 있습니다.</translation>
    </message>
    <message>
      <source>The file holds fewer or more values than it announces.</source>
      <translation>파일에 적힌 개수보다 값이 적거나 많습니다.</translation>
    </message>
    <message>
      <source>The file is empty.</source>
      <translation>파일이 비어 있습니다.</translation>
    </message>
    <message>
      <source>The file is in another format than the one being read.</source>
      <translation>읽으려는 형식과 다른 형식의 파일입니다.</translation>
    </message>
    <message>
      <source>The header (the counts at the top of the file) is missing or not as expected.</source>
      <translation>헤더(파일 맨 위의 개수)가 없거나 올바르지 않습니다.</translation>
    </message>
    <message>
      <source>The mesh was read but cannot be shown.</source>
      <translation>메시를 읽었지만 화면에 표시할 수 없습니다.</translation>
    </message>
    <message>
      <source>There is no such file.</source>
      <translation>그런 파일이 없습니다.</translation>
    </message>
    <message>
      <source>There is not enough memory to load the file.</source>
      <translation>파일을 불러올 메모리가 부족합니다.</translation>
    </message>
    <message>
      <source>This is a folder, not a mesh file.</source>
      <translation>메시 파일이 아니라 폴더입니다.</translation>
    </message>
    <message>
      <source>This is not a valid {format} file.</source>
      <translation>올바른 {format} 파일이 아닙니다.</translation>
    </message>
    <message>
      <source>course-format</source>
      <translation>강의 형식</translation>
    </message>
    <message>
      <source>mesh</source>
      <translation>메시</translation>
    </message>
    <message>
      <source>{lead} - {summary}</source>
      <translation>{lead} - {summary}</translation>
    </message>
  </context>
  <context>
    <name>LightingPanel</name>
    <message>
      <source>2x2: ambient, diffuse, specular, sum</source>
      <translation>2x2: 주변광, 확산광, 정반사광, 합</translation>
    </message>
    <message>
      <source>Apply</source>
      <translation>적용</translation>
    </message>
    <message>
      <source>Choose {what}</source>
      <translation>{what} 고르기</translation>
    </message>
    <message>
      <source>Colours</source>
      <translation>색</translation>
    </message>
    <message>
      <source>Lighting</source>
      <translation>조명</translation>
    </message>
    <message>
      <source>Lights</source>
      <translation>광원</translation>
    </message>
    <message>
      <source>Load...</source>
      <translation>불러오기...</translation>
    </message>
    <message>
      <source>Open shading state</source>
      <translation>셰이딩 상태 열기</translation>
    </message>
    <message>
      <source>Overlays</source>
      <translation>겹쳐 보기</translation>
    </message>
    <message>
      <source>Presets</source>
      <translation>프리셋</translation>
    </message>
    <message>
      <source>Reset</source>
      <translation>초기화</translation>
    </message>
    <message>
      <source>Save shading state</source>
      <translation>셰이딩 상태 저장</translation>
    </message>
    <message>
      <source>Save...</source>
      <translation>저장...</translation>
    </message>
    <message>
      <source>Shading state (*.json);;All files (*)</source>
      <translation>셰이딩 상태 (*.json);;모든 파일 (*)</translation>
    </message>
    <message>
      <source>Surface</source>
      <translation>표면</translation>
    </message>
    <message>
      <source>a built-in material and light</source>
      <translation>미리 정해 둔 재질과 조명</translation>
    </message>
    <message>
      <source>a short line along each vertex normal</source>
      <translation>정점 법선마다 그 방향으로 짧은 선</translation>
    </message>
    <message>
      <source>add, remove and choose the lights; the chosen one's kind, colours, attenuation and spotlight</source>
      <translation>광원을 추가, 삭제, 선택. 선택한 광원의 종류, 색, 감쇠, 스포트라이트</translation>
    </message>
    <message>
      <source>bounding box</source>
      <translation>경계 상자</translation>
    </message>
    <message>
      <source>built-in materials and lights; save or load every shading setting as JSON</source>
      <translation>미리 정해 둔 재질과 조명. 모든 셰이딩 설정을 JSON으로 저장하거나 불러오기</translation>
    </message>
    <message>
      <source>four views side by side: each term of the formula alone, and their sum</source>
      <translation>네 화면을 나란히: 식의 각 항만 따로, 그리고 그 합</translation>
    </message>
    <message>
      <source>light glyphs (q, a direction, a cone)</source>
      <translation>광원 표시 (q, 방향, 원뿔)</translation>
    </message>
    <message>
      <source>light glyphs, vertex normals, the box, the error map</source>
      <translation>광원 표시, 정점 법선, 경계 상자, 오차 지도</translation>
    </message>
    <message>
      <source>load the shading settings from a JSON file</source>
      <translation>JSON 파일에서 셰이딩 설정 불러오기</translation>
    </message>
    <message>
      <source>normal error heat map</source>
      <translation>법선 오차 히트맵</translation>
    </message>
    <message>
      <source>normals, crease angle, representation, terms, the 2x2 view</source>
      <translation>법선, 모서리 각도, 표시 방식, 표시할 항, 2x2 보기</translation>
    </message>
    <message>
      <source>off</source>
      <translation>끔</translation>
    </message>
    <message>
      <source>orbit: back to the view where the model fits; course: the viewer c back at the lecture's ({c})</source>
      <translation>궤도: 모델이 화면에 맞는 시점으로 되돌림. 강의: 시점 c를 강의의 ({c})로 되돌림</translation>
    </message>
    <message>
      <source>preset '{name}' applied</source>
      <translation>프리셋 '{name}' 적용됨</translation>
    </message>
    <message>
      <source>replace the material and the lights with the preset's (the camera and the surface settings stay)</source>
      <translation>재질과 광원을 프리셋의 것으로 바꿈 (카메라와 표면 설정은 그대로)</translation>
    </message>
    <message>
      <source>save every shading setting as a JSON file</source>
      <translation>모든 셰이딩 설정을 JSON 파일로 저장</translation>
    </message>
    <message>
      <source>shininess 0: 0^0 = 1, so the specular term fills the whole lit side</source>
      <translation>광택 지수 0: 0^0 = 1이므로 정반사 항이 빛 받는 쪽 전체를 채웁니다</translation>
    </message>
    <message>
      <source>specular</source>
      <translation>정반사 모델</translation>
    </message>
    <message>
      <source>state loaded from {path}</source>
      <translation>{path}에서 상태를 불러왔습니다</translation>
    </message>
    <message>
      <source>state saved to {path} (shading-lab render MESH --state {name} -o PICTURE draws the same)</source>
      <translation>{path}에 상태를 저장했습니다 (shading-lab render 메시 --state {name} -o 그림 으로 같은 그림을 그립니다)</translation>
    </message>
    <message>
      <source>the material's colour and the background</source>
      <translation>재질의 색과 배경</translation>
    </message>
    <message>
      <source>the model's bounding box (the HW#21 report's box)</source>
      <translation>모델의 경계 상자 (HW#21 보고서의 상자)</translation>
    </message>
    <message>
      <source>the surface coloured by the angle between its normals and the exact ones, 0-10 degrees, where the surface is known (analytic surfaces)</source>
      <translation>곡면을 아는 곳에서 (해석적 곡면), 법선과 정확한 법선 사이의 각도(0-10도)로 표면을 칠함</translation>
    </message>
    <message>
      <source>vertex normals</source>
      <translation>정점 법선</translation>
    </message>
    <message>
      <source>where the lights are: a ball at q (coloured Ld, grey when off), an arrow along a spot's axis or toward the origin for a directional light, and a marker at the view's edge toward a light outside it</source>
      <translation>광원의 위치: q에 공 (색은 Ld, 꺼지면 회색), 스포트라이트는 축을 따라, 방향광은 원점을 향해 화살표, 화면 밖의 광원은 그쪽 화면 가장자리에 표시</translation>
    </message>
    <message>
      <source>{path}: cannot write: {why}</source>
      <translation>{path}: 쓸 수 없습니다: {why}</translation>
    </message>
  </context>
  <context>
    <name>LightsBox</name>
    <message>
      <source>Add</source>
      <translation>추가</translation>
    </message>
    <message>
      <source>Lights</source>
      <translation>광원</translation>
    </message>
    <message>
      <source>Remove</source>
      <translation>삭제</translation>
    </message>
    <message>
      <source>add a light (a dimmer one, mirrored left of the selected light)</source>
      <translation>광원 추가 (선택한 광원을 왼쪽으로 대칭 이동한, 더 어두운 광원)</translation>
    </message>
    <message>
      <source>at most {n} lights</source>
      <translation>광원은 최대 {n}개입니다</translation>
    </message>
    <message>
      <source>attenuation {k}</source>
      <translation>감쇠 {k}</translation>
    </message>
    <message>
      <source>cutoff, exponent</source>
      <translation>차단각, 지수</translation>
    </message>
    <message>
      <source>directional</source>
      <translation>방향광</translation>
    </message>
    <message>
      <source>light {index}: {kind}</source>
      <translation>광원 {index}: {kind}</translation>
    </message>
    <message>
      <source>light {index}: {kind} (off)</source>
      <translation>광원 {index}: {kind} (꺼짐)</translation>
    </message>
    <message>
      <source>positional</source>
      <translation>점광원</translation>
    </message>
    <message>
      <source>q, light {index}</source>
      <translation>q, 광원 {index}</translation>
    </message>
    <message>
      <source>remove the selected light (one light always stays)</source>
      <translation>선택한 광원 삭제 (광원은 하나는 꼭 남습니다)</translation>
    </message>
    <message>
      <source>spot</source>
      <translation>스포트라이트</translation>
    </message>
    <message>
      <source>spot axis {a}</source>
      <translation>스포트라이트 축 {a}</translation>
    </message>
    <message>
      <source>the last light cannot be removed (switch it off instead)</source>
      <translation>마지막 광원은 삭제할 수 없습니다 (대신 끄세요)</translation>
    </message>
    <message>
      <source>up to {n} lights; the controls below edit the one selected</source>
      <translation>광원은 최대 {n}개. 아래 컨트롤은 선택한 광원을 편집합니다</translation>
    </message>
  </context>
  <context>
    <name>MainWindow</name>
    <message>
      <source>Shading Lab</source>
      <translation>Shading Lab</translation>
    </message>
    <message>
      <source>every shading setting is the lecture's again (Ctrl+Z undoes)</source>
      <translation>모든 셰이딩 설정이 강의 기본값으로 돌아갔습니다 (Ctrl+Z로 되돌리기)</translation>
    </message>
    <message>
      <source>loading {path} cancelled</source>
      <translation>{path} 불러오기를 취소했습니다</translation>
    </message>
    <message>
      <source>no surface under the pointer</source>
      <translation>포인터 아래에 표면이 없습니다</translation>
    </message>
    <message>
      <source>normal error against the exact {surface}: max {max:.2f} deg, mean {mean:.2f} deg</source>
      <translation>정확한 {surface}에 대한 법선 오차: 최대 {max:.2f}도, 평균 {mean:.2f}도</translation>
    </message>
    <message>
      <source>normal error: {why}</source>
      <translation>법선 오차: {why}</translation>
    </message>
    <message>
      <source>settings: the saved window geometry is invalid; using the default</source>
      <translation>설정: 저장된 창 위치와 크기가 잘못되어 기본값을 씁니다</translation>
    </message>
    <message>
      <source>the course camera is fixed: switch to orbit to move the view</source>
      <translation>강의 카메라는 고정되어 있습니다. 시점을 움직이려면 궤도 카메라로 바꾸세요</translation>
    </message>
  </context>
  <context>
    <name>MeshLoader</name>
    <message>
      <source>Cancel</source>
      <translation>취소</translation>
    </message>
    <message>
      <source>Loading {name}...</source>
      <translation>{name} 불러오는 중...</translation>
    </message>
    <message>
      <source>Preparing {name} for the screen...</source>
      <translation>{name}을(를) 화면에 표시할 준비 중...</translation>
    </message>
    <message>
      <source>Reading {name}...</source>
      <translation>{name} 읽는 중...</translation>
    </message>
  </context>
  <context>
    <name>PointReadout</name>
    <message>
      <source>- (no light is on)</source>
      <translation>- (켜진 광원 없음)</translation>
    </message>
    <message>
      <source>Click the surface to see p and the vectors l, v, n, r there.</source>
      <translation>표면을 클릭하면 그 점 p와 벡터 l, v, n, r을 볼 수 있습니다.</translation>
    </message>
    <message>
      <source>I = ambient + diffuse + specular, clamped to [0, 1]</source>
      <translation>I = 주변광 + 확산광 + 정반사광, [0, 1]로 자름</translation>
    </message>
    <message>
      <source>Ka La of the chosen light (RGB)</source>
      <translation>선택한 광원의 Ka La (RGB)</translation>
    </message>
    <message>
      <source>Ka La summed over the lights that are on (RGB)</source>
      <translation>켜진 광원들에 대한 Ka La의 합 (RGB)</translation>
    </message>
    <message>
      <source>Picked point</source>
      <translation>선택한 점</translation>
    </message>
    <message>
      <source>ambient</source>
      <translation>주변광</translation>
    </message>
    <message>
      <source>att spot Kd Ld max(l.n, 0) of the chosen light (RGB)</source>
      <translation>선택한 광원의 att spot Kd Ld max(l.n, 0) (RGB)</translation>
    </message>
    <message>
      <source>att spot Ks Ls S of the chosen light (RGB; 0 where l.n &lt;= 0)</source>
      <translation>선택한 광원의 att spot Ks Ls S (RGB; l.n &lt;= 0이면 0)</translation>
    </message>
    <message>
      <source>att, spot</source>
      <translation>att, spot</translation>
    </message>
    <message>
      <source>diffuse</source>
      <translation>확산광</translation>
    </message>
    <message>
      <source>its ambient</source>
      <translation>이 광원의 주변광</translation>
    </message>
    <message>
      <source>its diffuse</source>
      <translation>이 광원의 확산광</translation>
    </message>
    <message>
      <source>its specular</source>
      <translation>이 광원의 정반사광</translation>
    </message>
    <message>
      <source>light</source>
      <translation>광원</translation>
    </message>
    <message>
      <source>light {index}</source>
      <translation>광원 {index}</translation>
    </message>
    <message>
      <source>picked point</source>
      <translation>선택한 점의 값</translation>
    </message>
    <message>
      <source>pixel {x}, {y}</source>
      <translation>픽셀 {x}, {y}</translation>
    </message>
    <message>
      <source>specular</source>
      <translation>정반사광</translation>
    </message>
    <message>
      <source>the chosen light's distance attenuation 1/(a + b d + c d^2) and spotlight factor</source>
      <translation>선택한 광원의 거리 감쇠 1/(a + b d + c d^2)와 스포트라이트 계수</translation>
    </message>
    <message>
      <source>the diffuse terms summed over the lights (RGB)</source>
      <translation>광원들에 대한 확산광 항의 합 (RGB)</translation>
    </message>
    <message>
      <source>the halfway vector h = (l + v)/|l + v| (the Blinn-Phong specular term uses n.h)</source>
      <translation>중간 벡터 h = (l + v)/|l + v| (Blinn-Phong 정반사 항은 n.h를 씀)</translation>
    </message>
    <message>
      <source>the light whose vectors, factors and terms the rows below show</source>
      <translation>아래 줄들이 벡터, 계수, 항을 보여 주는 광원</translation>
    </message>
    <message>
      <source>the perfect reflector r = 2(l.n)n - l (the Phong specular term uses r.v)</source>
      <translation>완전 반사 벡터 r = 2(l.n)n - l (Phong 정반사 항은 r.v를 씀)</translation>
    </message>
    <message>
      <source>the specular terms summed over the lights (RGB)</source>
      <translation>광원들에 대한 정반사광 항의 합 (RGB)</translation>
    </message>
    <message>
      <source>the surface point (scene coordinates)</source>
      <translation>표면 위의 점 (장면 좌표)</translation>
    </message>
    <message>
      <source>the unit normal at p</source>
      <translation>p에서의 단위 법선</translation>
    </message>
    <message>
      <source>unit vector from p toward the chosen light (q - p normalised, or q for a directional light)</source>
      <translation>p에서 선택한 광원을 향하는 단위 벡터 (q - p를 정규화, 방향광이면 q)</translation>
    </message>
    <message>
      <source>unit vector from p toward the viewer c</source>
      <translation>p에서 시점 c를 향하는 단위 벡터</translation>
    </message>
  </context>
  <context>
    <name>QFileDialog</name>
    <message>
      <source>&amp;Look in:</source>
      <translation>다음에서 찾기(&amp;L):</translation>
    </message>
    <message>
      <source>Files of &amp;type:</source>
      <translation>파일 형식(&amp;T):</translation>
    </message>
  </context>
  <context>
    <name>SceneView</name>
    <message>
      <source>light {index}</source>
      <translation>광원 {index}</translation>
    </message>
    <message>
      <source>the full frame could not be drawn: {why}</source>
      <translation>전체 프레임을 그리지 못했습니다: {why}</translation>
    </message>
  </context>
  <context>
    <name>StatusBar</name>
    <message>
      <source>angle</source>
      <translation>각도</translation>
    </message>
    <message>
      <source>area</source>
      <translation>면적</translation>
    </message>
    <message>
      <source>centre ({x:.6g}, {y:.6g}, {z:.6g}), box {lx:.6g} x {ly:.6g} x {lz:.6g}</source>
      <translation>중심 ({x:.6g}, {y:.6g}, {z:.6g}), 상자 {lx:.6g} x {ly:.6g} x {lz:.6g}</translation>
    </message>
    <message>
      <source>constant</source>
      <translation>균등</translation>
    </message>
    <message>
      <source>file</source>
      <translation>파일</translation>
    </message>
    <message>
      <source>max</source>
      <translation>Max</translation>
    </message>
    <message>
      <source>no model</source>
      <translation>모델 없음</translation>
    </message>
    <message>
      <source>normals: {source}</source>
      <translation>법선: {source}</translation>
    </message>
    <message>
      <source>the last frame's time</source>
      <translation>마지막 프레임의 시간</translation>
    </message>
    <message>
      <source>the last frame's time, drawn with the level-of-detail stand-in</source>
      <translation>마지막 프레임의 시간, LOD 대체 메시로 그림</translation>
    </message>
    <message>
      <source>where the shaded normals come from (Lighting &gt; normals)</source>
      <translation>셰이딩에 쓰는 법선의 출처 (조명 &gt; 법선)</translation>
    </message>
    <message>
      <source>{points:,} vertices, {faces:,} faces</source>
      <translation>정점 {points:,}개, 면 {faces:,}개</translation>
    </message>
  </context>
  <context>
    <name>SurfacePanel</name>
    <message>
      <source>Cancel</source>
      <translation>취소</translation>
    </message>
    <message>
      <source>Choosing the detail of {name} at {w}x{h}: rendering the reference (level {level})...</source>
      <translation>{w}x{h}에서 {name}의 세밀도를 고르는 중: 기준(단계 {level})을 렌더링하는 중...</translation>
    </message>
    <message>
      <source>Choosing the detail of {name}: tried {done} of {total} levels...</source>
      <translation>{name}의 세밀도를 고르는 중: {total}개 단계 중 {done}개 시도함...</translation>
    </message>
    <message>
      <source>Re-choose</source>
      <translation>다시 고르기</translation>
    </message>
    <message>
      <source>Shading Lab: detail</source>
      <translation>Shading Lab: 세밀도</translation>
    </message>
    <message>
      <source>Show</source>
      <translation>보기</translation>
    </message>
    <message>
      <source>Surface</source>
      <translation>곡면</translation>
    </message>
    <message>
      <source>an exact surface: Newell's Bezier teapot, or a parametric (u, v) or implicit sphere, torus or ellipsoid 1:2:3</source>
      <translation>정확한 곡면: Newell의 Bezier 찻주전자, 또는 매개변수 (u, v)나 음함수로 된 구, 토러스, 1:2:3 타원체</translation>
    </message>
    <message>
      <source>automatic</source>
      <translation>자동</translation>
    </message>
    <message>
      <source>automatic: the coarsest level whose picture at this window size and view differs from a much finer one by at most 1/255 mean and 8/255 max</source>
      <translation>자동: 지금 창 크기와 시점에서 훨씬 세밀한 단계와의 차이가 평균 1/255, 최대 8/255 이하인 가장 거친 단계</translation>
    </message>
    <message>
      <source>choose the level again for the current view and window size</source>
      <translation>지금 시점과 창 크기에 맞춰 단계를 다시 고름</translation>
    </message>
    <message>
      <source>detail</source>
      <translation>세밀도</translation>
    </message>
    <message>
      <source>ellipsoid</source>
      <translation>타원체</translation>
    </message>
    <message>
      <source>ellipsoid (implicit)</source>
      <translation>타원체 (음함수)</translation>
    </message>
    <message>
      <source>ellipsoid (u, v)</source>
      <translation>타원체 (u, v)</translation>
    </message>
    <message>
      <source>ellipsoid-uv</source>
      <translation>타원체(uv)</translation>
    </message>
    <message>
      <source>level {level} ({level} grid samples per axis)</source>
      <translation>단계 {level} (축마다 격자 표본 {level}개)</translation>
    </message>
    <message>
      <source>level {level} ({level} x {level} cells per patch)</source>
      <translation>단계 {level} (패치마다 {level} x {level} 칸)</translation>
    </message>
    <message>
      <source>level {level} ({level} x {twice} samples in u, v)</source>
      <translation>단계 {level} (u, v로 {level} x {twice} 표본)</translation>
    </message>
    <message>
      <source>level {level} ({n} triangles)</source>
      <translation>단계 {level} (삼각형 {n}개)</translation>
    </message>
    <message>
      <source>level {level} ({n} triangles) is the coarsest whose interior pixels differ from level {reference} by mean {mean}/255 &lt;= {mean_tol}/255 and max {worst}/255 &lt;= {max_tol}/255 at {size}</source>
      <translation>단계 {level} (삼각형 {n}개): {size}에서 내부 픽셀이 단계 {reference}와 평균 {mean}/255 &lt;= {mean_tol}/255, 최대 {worst}/255 &lt;= {max_tol}/255만큼 다른 가장 거친 단계</translation>
    </message>
    <message>
      <source>no level up to {level} meets the bound (finest: mean {mean}/255, max {worst}/255): using level {last}</source>
      <translation>단계 {level}까지 기준을 만족하는 단계가 없습니다 (가장 세밀한 단계: 평균 {mean}/255, 최대 {worst}/255). 단계 {last}를 씁니다</translation>
    </message>
    <message>
      <source>show the surface at the chosen detail instead of the mesh file</source>
      <translation>메시 파일 대신 고른 세밀도의 곡면을 보여 줌</translation>
    </message>
    <message>
      <source>showing the mesh file; press Show for an exact surface</source>
      <translation>메시 파일을 보여 주는 중. 정확한 곡면을 보려면 보기를 누르세요</translation>
    </message>
    <message>
      <source>sphere</source>
      <translation>구</translation>
    </message>
    <message>
      <source>sphere (implicit)</source>
      <translation>구 (음함수)</translation>
    </message>
    <message>
      <source>sphere (subdivided tetrahedron)</source>
      <translation>구 (세분한 사면체)</translation>
    </message>
    <message>
      <source>sphere (u, v)</source>
      <translation>구 (u, v)</translation>
    </message>
    <message>
      <source>sphere-tetra</source>
      <translation>구(사면체)</translation>
    </message>
    <message>
      <source>sphere-uv</source>
      <translation>구(uv)</translation>
    </message>
    <message>
      <source>surface</source>
      <translation>종류</translation>
    </message>
    <message>
      <source>teapot</source>
      <translation>찻주전자</translation>
    </message>
    <message>
      <source>teapot (Bezier)</source>
      <translation>찻주전자 (Bezier)</translation>
    </message>
    <message>
      <source>torus</source>
      <translation>토러스</translation>
    </message>
    <message>
      <source>torus (implicit)</source>
      <translation>토러스 (음함수)</translation>
    </message>
    <message>
      <source>torus (u, v)</source>
      <translation>토러스 (u, v)</translation>
    </message>
    <message>
      <source>torus-uv</source>
      <translation>토러스(uv)</translation>
    </message>
    <message>
      <source>{name} (level {level})</source>
      <translation>{name} (단계 {level})</translation>
    </message>
    <message>
      <source>{name}: automatic chose level {level} ({n} triangles) in {seconds:.1f} s (tried {tried}): {reason}</source>
      <translation>{name}: 자동으로 {seconds:.1f}초 만에 단계 {level} (삼각형 {n}개)를 골랐습니다 (시도: {tried}): {reason}</translation>
    </message>
    <message>
      <source>{name}: automatic detail: {reason}</source>
      <translation>{name}: 자동 세밀도: {reason}</translation>
    </message>
    <message>
      <source>{name}: cannot show the surface: {why}</source>
      <translation>{name}: 곡면을 보여 줄 수 없습니다: {why}</translation>
    </message>
    <message>
      <source>{name}: choosing the detail was cancelled; the model on screen stays</source>
      <translation>{name}: 세밀도 고르기를 취소했습니다. 화면의 모델은 그대로입니다</translation>
    </message>
    <message>
      <source>{name}: fixed {level}, {n} triangles</source>
      <translation>{name}: 고정 {level}, 삼각형 {n}개</translation>
    </message>
  </context>
  <context>
    <name>ViewInput</name>
    <message>
      <source>the course camera is fixed: switch to orbit to turn the model</source>
      <translation>강의 카메라는 고정되어 있습니다. 모델을 돌리려면 궤도 카메라로 바꾸세요</translation>
    </message>
  </context>
  <context>
    <name>WindowFiles</name>
    <message>
      <source>All files</source>
      <translation>모든 파일</translation>
    </message>
    <message>
      <source>All supported meshes</source>
      <translation>지원하는 모든 메시</translation>
    </message>
    <message>
      <source>Course meshes</source>
      <translation>강의 메시</translation>
    </message>
    <message>
      <source>Legacy VTK</source>
      <translation>레거시 VTK</translation>
    </message>
    <message>
      <source>Newell's teapot has {n} faces at its poles that repeat a vertex; kept</source>
      <translation>Newell의 찻주전자는 극점에 같은 정점을 되풀이하는 면이 {n}개 있습니다 (그대로 둠)</translation>
    </message>
    <message>
      <source>Open mesh</source>
      <translation>메시 열기</translation>
    </message>
    <message>
      <source>a file is loading already; wait or cancel it first</source>
      <translation>이미 파일을 불러오는 중입니다. 기다리거나 먼저 취소하세요</translation>
    </message>
    <message>
      <source>loading {path}...</source>
      <translation>{path} 불러오는 중...</translation>
    </message>
    <message>
      <source>no model is loaded: open one before exporting</source>
      <translation>불러온 모델이 없습니다. 내보내기 전에 모델을 여세요</translation>
    </message>
    <message>
      <source>note: {note}</source>
      <translation>참고: {note}</translation>
    </message>
    <message>
      <source>nothing to reload</source>
      <translation>다시 불러올 파일이 없습니다</translation>
    </message>
    <message>
      <source>opened {path} ({ms:.0f} ms to show)</source>
      <translation>{path}을(를) 열었습니다 (표시까지 {ms:.0f} ms)</translation>
    </message>
    <message>
      <source>some corners name no normal: normals computed with angle weights</source>
      <translation>법선이 없는 꼭짓점이 있어 각도 가중치로 법선을 계산했습니다</translation>
    </message>
    <message>
      <source>wrote {path}</source>
      <translation>{path}에 썼습니다</translation>
    </message>
    <message>
      <source>{n} face(s) repeat a vertex index (degenerate, kept)</source>
      <translation>면 {n}개가 같은 정점 번호를 되풀이합니다 (퇴화된 면, 그대로 둠)</translation>
    </message>
    <message>
      <source>{n} normal(s) were not unit length (normalised)</source>
      <translation>법선 {n}개가 단위 길이가 아니었습니다 (정규화함)</translation>
    </message>
    <message>
      <source>{n} point(s) were split where their faces give them different normals</source>
      <translation>면마다 법선이 다른 점 {n}개를 나누었습니다</translation>
    </message>
  </context>
  <context>
    <name>help</name>
    <message>
      <source> or </source>
      <translation> 또는 </translation>
    </message>
    <message>
      <source>About Shading Lab</source>
      <translation>Shading Lab 정보</translation>
    </message>
    <message>
      <source>Architecture</source>
      <translation>구조</translation>
    </message>
    <message>
      <source>Benchmarks</source>
      <translation>성능 측정</translation>
    </message>
    <message>
      <source>Keyboard and mouse</source>
      <translation>키보드와 마우스</translation>
    </message>
    <message>
      <source>Level of detail</source>
      <translation>세밀도 조절 (LOD)</translation>
    </message>
    <message>
      <source>Lighting</source>
      <translation>조명</translation>
    </message>
    <message>
      <source>ParaView</source>
      <translation>ParaView</translation>
    </message>
    <message>
      <source>Shading Lab documentation</source>
      <translation>Shading Lab 문서</translation>
    </message>
    <message>
      <source>Shading and the cameras</source>
      <translation>셰이딩과 카메라</translation>
    </message>
    <message>
      <source>The command line</source>
      <translation>명령줄</translation>
    </message>
    <message>
      <source>The course format</source>
      <translation>강의 파일 형식</translation>
    </message>
    <message>
      <source>The lecture's Phong shading of a triangle mesh, live and offscreen. MIT licence.</source>
      <translation>강의의 삼각형 메시 Phong 셰이딩을 실시간으로, 그리고 화면 밖에서. MIT 라이선스.</translation>
    </message>
    <message>
      <source>The web page and Jupyter</source>
      <translation>웹 페이지와 Jupyter</translation>
    </message>
    <message>
      <source>The window</source>
      <translation>창</translation>
    </message>
    <message>
      <source>These pages are in English only; the menus, the docks and the Keyboard and mouse page are in the window's language.</source>
      <translation>이 설명서 페이지는 영어로만 되어 있습니다. 메뉴와 도크, '키보드와 마우스' 페이지는 창의 언어로 나옵니다.</translation>
    </message>
    <message>
      <source>Vertex normals</source>
      <translation>정점 법선</translation>
    </message>
    <message>
      <source>drop it on the window</source>
      <translation>창에 끌어 놓기</translation>
    </message>
    <message>
      <source>key or gesture</source>
      <translation>키 또는 동작</translation>
    </message>
    <message>
      <source>left click</source>
      <translation>왼쪽 클릭</translation>
    </message>
    <message>
      <source>left drag</source>
      <translation>왼쪽 끌기</translation>
    </message>
    <message>
      <source>nearer or farther (orbit camera)</source>
      <translation>가까이 또는 멀리 (궤도 카메라)</translation>
    </message>
    <message>
      <source>open a mesh file</source>
      <translation>메시 파일 열기</translation>
    </message>
    <message>
      <source>probe the point: p, n, l, v, r and the terms in the readout</source>
      <translation>그 점 살펴보기: 선택한 점 창에 p, n, l, v, r과 각 항</translation>
    </message>
    <message>
      <source>turn the model (orbit camera)</source>
      <translation>모델 돌리기 (궤도 카메라)</translation>
    </message>
    <message>
      <source>unknown</source>
      <translation>알 수 없음</translation>
    </message>
    <message>
      <source>what</source>
      <translation>기능</translation>
    </message>
    <message>
      <source>wheel</source>
      <translation>휠</translation>
    </message>
  </context>
  <context>
    <name>menus</name>
    <message>
      <source>&amp;About Shading Lab</source>
      <translation>Shading Lab 정보(&amp;A)</translation>
    </message>
    <message>
      <source>&amp;Documentation</source>
      <translation>문서(&amp;D)</translation>
    </message>
    <message>
      <source>&amp;Edit</source>
      <translation>편집(&amp;E)</translation>
    </message>
    <message>
      <source>&amp;Export Screenshot...</source>
      <translation>스크린샷 내보내기(&amp;E)...</translation>
    </message>
    <message>
      <source>&amp;File</source>
      <translation>파일(&amp;F)</translation>
    </message>
    <message>
      <source>&amp;Help</source>
      <translation>도움말(&amp;H)</translation>
    </message>
    <message>
      <source>&amp;Keyboard and mouse</source>
      <translation>키보드와 마우스(&amp;K)</translation>
    </message>
    <message>
      <source>&amp;Language</source>
      <translation>언어(&amp;L)</translation>
    </message>
    <message>
      <source>&amp;Open...</source>
      <translation>열기(&amp;O)...</translation>
    </message>
    <message>
      <source>&amp;Quit</source>
      <translation>끝내기(&amp;Q)</translation>
    </message>
    <message>
      <source>&amp;Redo</source>
      <translation>다시 실행(&amp;R)</translation>
    </message>
    <message>
      <source>&amp;Reload</source>
      <translation>다시 불러오기(&amp;R)</translation>
    </message>
    <message>
      <source>&amp;Undo</source>
      <translation>실행 취소(&amp;U)</translation>
    </message>
    <message>
      <source>&amp;View</source>
      <translation>보기(&amp;V)</translation>
    </message>
    <message>
      <source>2x2 terms view</source>
      <translation>2x2 항별 보기</translation>
    </message>
    <message>
      <source>Fit the view (orbit)</source>
      <translation>화면에 맞추기 (궤도)</translation>
    </message>
    <message>
      <source>Hide all docks</source>
      <translation>모든 도킹 창 숨기기</translation>
    </message>
    <message>
      <source>Open &amp;Recent</source>
      <translation>최근 파일 열기(&amp;R)</translation>
    </message>
    <message>
      <source>Open shading &amp;state...</source>
      <translation>셰이딩 상태 열기(&amp;S)...</translation>
    </message>
    <message>
      <source>Reset camera</source>
      <translation>카메라 초기화</translation>
    </message>
    <message>
      <source>Reset to the &amp;lecture's defaults</source>
      <translation>강의 기본값으로 되돌리기(&amp;L)</translation>
    </message>
    <message>
      <source>Save shading st&amp;ate...</source>
      <translation>셰이딩 상태 저장(&amp;A)...</translation>
    </message>
    <message>
      <source>Show the docks</source>
      <translation>도킹 창 보이기</translation>
    </message>
  </context>
  <context>
    <name>options</name>
    <message>
      <source>Blinn-Phong: (n.h)^shininess</source>
      <translation>Blinn-Phong: (n.h)^shininess</translation>
    </message>
    <message>
      <source>Flat</source>
      <translation>플랫 (면마다)</translation>
    </message>
    <message>
      <source>Gouraud (per vertex)</source>
      <translation>Gouraud (정점마다)</translation>
    </message>
    <message>
      <source>La (ambient)</source>
      <translation>La (주변광)</translation>
    </message>
    <message>
      <source>La: the light's ambient colour ({range}); the ambient term adds Ka La over the lights that are on</source>
      <translation>La: 광원의 주변광 색 ({range}). 주변광 항은 켜진 광원마다 Ka La를 더합니다</translation>
    </message>
    <message>
      <source>Ld (diffuse)</source>
      <translation>Ld (확산광)</translation>
    </message>
    <message>
      <source>Ld: the light's diffuse colour ({range})</source>
      <translation>Ld: 광원의 확산광 색 ({range})</translation>
    </message>
    <message>
      <source>Ls (specular)</source>
      <translation>Ls (정반사광)</translation>
    </message>
    <message>
      <source>Ls: the light's specular colour ({range})</source>
      <translation>Ls: 광원의 정반사광 색 ({range})</translation>
    </message>
    <message>
      <source>Max's weights</source>
      <translation>Max 가중치</translation>
    </message>
    <message>
      <source>Phong (per pixel)</source>
      <translation>Phong (픽셀마다)</translation>
    </message>
    <message>
      <source>Phong: (r.v)^shininess</source>
      <translation>Phong: (r.v)^shininess</translation>
    </message>
    <message>
      <source>a cone of light around the axis s (positional lights only)</source>
      <translation>축 s를 둘러싼 빛의 원뿔 (점광원만)</translation>
    </message>
    <message>
      <source>all (ambient + diffuse + specular)</source>
      <translation>전체 (주변광 + 확산광 + 정반사광)</translation>
    </message>
    <message>
      <source>ambient only</source>
      <translation>주변광만</translation>
    </message>
    <message>
      <source>angle weights</source>
      <translation>각도 가중치</translation>
    </message>
    <message>
      <source>area weights</source>
      <translation>면적 가중치</translation>
    </message>
    <message>
      <source>att = 1 / (a + b d + c d^2), d the distance to q in scene units; {range}</source>
      <translation>att = 1 / (a + b d + c d^2), d는 장면 단위로 잰 q까지의 거리. {range}</translation>
    </message>
    <message>
      <source>attenuation</source>
      <translation>감쇠</translation>
    </message>
    <message>
      <source>axis s</source>
      <translation>축 s</translation>
    </message>
    <message>
      <source>background</source>
      <translation>배경</translation>
    </message>
    <message>
      <source>camera</source>
      <translation>카메라</translation>
    </message>
    <message>
      <source>camera_position</source>
      <translation>시점 c</translation>
    </message>
    <message>
      <source>camera_position: viewer c in scene units: v = (c - p)/|c - p| in both cameras, and where the orbit camera stands</source>
      <translation>시점 c: 장면 단위의 관찰자 위치. 두 카메라 모두 v = (c - p)/|c - p|이며, 궤도 카메라가 서는 곳</translation>
    </message>
    <message>
      <source>constant weights</source>
      <translation>균등 가중치</translation>
    </message>
    <message>
      <source>course (identity view, HW#21)</source>
      <translation>강의 (항등 뷰, HW#21)</translation>
    </message>
    <message>
      <source>course: identity view and projection, the lecture's picture (HW#21); orbit: a perspective camera you turn with the mouse</source>
      <translation>강의: 뷰와 투영이 항등 행렬인 강의의 그림 (HW#21). 궤도: 마우스로 돌리는 원근 카메라</translation>
    </message>
    <message>
      <source>crease angle</source>
      <translation>모서리 각도</translation>
    </message>
    <message>
      <source>cutoff</source>
      <translation>차단각</translation>
    </message>
    <message>
      <source>deg</source>
      <translation>도</translation>
    </message>
    <message>
      <source>diffuse only</source>
      <translation>확산광만</translation>
    </message>
    <message>
      <source>directional (from q)</source>
      <translation>방향광 (q에서)</translation>
    </message>
    <message>
      <source>flat: one normal per face; Gouraud: the formula at the vertices, colours interpolated; Phong: normals interpolated, the formula per pixel</source>
      <translation>플랫: 면마다 법선 하나. Gouraud: 정점에서 식을 계산하고 색을 보간. Phong: 법선을 보간하고 픽셀마다 식을 계산</translation>
    </message>
    <message>
      <source>from file</source>
      <translation>파일의 법선</translation>
    </message>
    <message>
      <source>interpolation</source>
      <translation>보간</translation>
    </message>
    <message>
      <source>ka</source>
      <translation>ka</translation>
    </message>
    <message>
      <source>ka: ambient reflection coefficient, {range}</source>
      <translation>ka: 주변광 반사 계수, {range}</translation>
    </message>
    <message>
      <source>ka_color</source>
      <translation>ka 색</translation>
    </message>
    <message>
      <source>ka_color: ambient tint; None: the material colour</source>
      <translation>ka 색: 주변광의 색조. 없으면 재질 색</translation>
    </message>
    <message>
      <source>kd</source>
      <translation>kd</translation>
    </message>
    <message>
      <source>kd: diffuse reflection coefficient, {range}</source>
      <translation>kd: 확산 반사 계수, {range}</translation>
    </message>
    <message>
      <source>kd_color</source>
      <translation>kd 색</translation>
    </message>
    <message>
      <source>kd_color: diffuse tint; None: the material colour</source>
      <translation>kd 색: 확산광의 색조. 없으면 재질 색</translation>
    </message>
    <message>
      <source>ks</source>
      <translation>ks</translation>
    </message>
    <message>
      <source>ks: specular reflection coefficient, {range}</source>
      <translation>ks: 정반사 계수, {range}</translation>
    </message>
    <message>
      <source>ks_color</source>
      <translation>ks 색</translation>
    </message>
    <message>
      <source>ks_color: specular tint; None: white</source>
      <translation>ks 색: 정반사광의 색조. 없으면 흰색</translation>
    </message>
    <message>
      <source>material colour</source>
      <translation>재질 색</translation>
    </message>
    <message>
      <source>normals</source>
      <translation>법선</translation>
    </message>
    <message>
      <source>on</source>
      <translation>켜기</translation>
    </message>
    <message>
      <source>one of {choices}</source>
      <translation>{choices} 중 하나</translation>
    </message>
    <message>
      <source>orbit (perspective)</source>
      <translation>궤도 (원근)</translation>
    </message>
    <message>
      <source>positional</source>
      <translation>점광원</translation>
    </message>
    <message>
      <source>positional (point at q)</source>
      <translation>점광원 (q의 점)</translation>
    </message>
    <message>
      <source>positional: a point at q; directional: parallel light from q toward the origin</source>
      <translation>점광원: q에 있는 점. 방향광: q에서 원점 쪽으로 오는 평행광</translation>
    </message>
    <message>
      <source>q (model box units)</source>
      <translation>q (모델 상자 단위)</translation>
    </message>
    <message>
      <source>q in scene units: the fitted model spans [-1, 1]; a directional light shines from q toward the origin</source>
      <translation>장면 단위의 q: 맞춘 모델은 [-1, 1]에 걸칩니다. 방향광은 q에서 원점 쪽으로 비춥니다</translation>
    </message>
    <message>
      <source>representation</source>
      <translation>표시 방식</translation>
    </message>
    <message>
      <source>shininess</source>
      <translation>광택 지수 (shininess)</translation>
    </message>
    <message>
      <source>show one term of the formula alone, or all three</source>
      <translation>식의 한 항만, 또는 세 항 모두 보여 줌</translation>
    </message>
    <message>
      <source>specular</source>
      <translation>정반사 모델</translation>
    </message>
    <message>
      <source>specular only</source>
      <translation>정반사광만</translation>
    </message>
    <message>
      <source>split vertices along edges sharper than this angle, {range} (off: 0)</source>
      <translation>이 각도보다 날카로운 모서리를 따라 정점을 나눔, {range} (끔: 0)</translation>
    </message>
    <message>
      <source>spot exponent</source>
      <translation>스포트라이트 지수</translation>
    </message>
    <message>
      <source>spotlight</source>
      <translation>스포트라이트</translation>
    </message>
    <message>
      <source>surface</source>
      <translation>면</translation>
    </message>
    <message>
      <source>terms</source>
      <translation>표시할 항</translation>
    </message>
    <message>
      <source>the background colour behind the model</source>
      <translation>모델 뒤의 배경 색</translation>
    </message>
    <message>
      <source>the cone's axis s, any length</source>
      <translation>원뿔의 축 s, 길이는 상관없음</translation>
    </message>
    <message>
      <source>the cone's half-angle theta, {range}: outside the cone a point gets only the ambient term</source>
      <translation>원뿔의 반각 theta, {range}: 원뿔 밖의 점은 주변광 항만 받습니다</translation>
    </message>
    <message>
      <source>the falloff inside the cone: spot = max(-l.s, 0)^e</source>
      <translation>원뿔 안에서 줄어드는 정도: spot = max(-l.s, 0)^e</translation>
    </message>
    <message>
      <source>the material's colour: the tint of the ambient and diffuse terms</source>
      <translation>재질의 색: 주변광 항과 확산광 항의 색조</translation>
    </message>
    <message>
      <source>the specular exponent, {range} (logarithmic slider; its left end is 0, where 0^0 = 1 makes the highlight fill the lit side)</source>
      <translation>정반사 지수, {range} (로그 눈금 슬라이더. 왼쪽 끝은 0이며, 0^0 = 1이라 하이라이트가 빛 받는 쪽 전체를 채웁니다)</translation>
    </message>
    <message>
      <source>the specular term: Phong's reflection vector r or Blinn's halfway vector h</source>
      <translation>정반사 항: Phong의 반사 벡터 r 또는 Blinn의 중간 벡터 h</translation>
    </message>
    <message>
      <source>the surface, or its edges only</source>
      <translation>면, 또는 모서리만</translation>
    </message>
    <message>
      <source>the vertex normals shaded: the file's, or computed with a weighting</source>
      <translation>셰이딩에 쓰는 정점 법선: 파일의 것, 또는 가중치로 계산한 것</translation>
    </message>
    <message>
      <source>whether this light shines (an off light adds nothing, not even La)</source>
      <translation>이 광원을 켤지 (꺼진 광원은 La도 더하지 않습니다)</translation>
    </message>
    <message>
      <source>wireframe</source>
      <translation>와이어프레임</translation>
    </message>
    <message>
      <source>{lo} to {hi}</source>
      <translation>{lo}~{hi}</translation>
    </message>
    <message>
      <source>{range} per channel</source>
      <translation>채널마다 {range}</translation>
    </message>
    <message>
      <source>{range} per component</source>
      <translation>성분마다 {range}</translation>
    </message>
    <message>
      <source>{range}, not all zero</source>
      <translation>{range}, 모두 0은 아님</translation>
    </message>
    <message>
      <source>{range}; a &gt; 0, c &gt;= 0, and b &gt;= 0 or b^2 &lt; 4 a c</source>
      <translation>{range}; a &gt; 0, c &gt;= 0, 그리고 b &gt;= 0 또는 b^2 &lt; 4 a c</translation>
    </message>
  </context>
  <context>
    <name>presets</name>
    <message>
      <source>coloured lights</source>
      <translation>색 조명</translation>
    </message>
    <message>
      <source>lecture</source>
      <translation>강의</translation>
    </message>
    <message>
      <source>matte clay</source>
      <translation>무광 점토</translation>
    </message>
    <message>
      <source>metal</source>
      <translation>금속</translation>
    </message>
    <message>
      <source>plastic</source>
      <translation>플라스틱</translation>
    </message>
  </context>
  <context>
    <name>surfaces</name>
    <message>
      <source>Bezier teapot</source>
      <translation>Bezier 찻주전자</translation>
    </message>
    <message>
      <source>no analytic surface is known for this mesh</source>
      <translation>이 메시에 대해 알려진 해석적 곡면이 없습니다</translation>
    </message>
    <message>
      <source>sphere</source>
      <translation>구</translation>
    </message>
  </context>
  <context>
    <name>widgets</name>
    <message>
      <source>Choose a colour</source>
      <translation>색 고르기</translation>
    </message>
    <message>
      <source>{lo} to {hi}</source>
      <translation>{lo}~{hi}</translation>
    </message>
    <message>
      <source>{what}: {text} cannot be typed here (digits, at most {decimals} decimals); kept {kept}</source>
      <translation>{what}: 여기에는 {text}을(를) 입력할 수 없습니다 (숫자, 소수점 아래 최대 {decimals}자리). {kept}을(를) 유지합니다</translation>
    </message>
    <message>
      <source>{what}: {text} is not a number; kept {kept}</source>
      <translation>{what}: {text}은(는) 숫자가 아닙니다. {kept}을(를) 유지합니다</translation>
    </message>
    <message>
      <source>{what}: {value} is outside {range}; kept {kept}</source>
      <translation>{what}: {value}은(는) {range} 밖입니다. {kept}을(를) 유지합니다</translation>
    </message>
    <message>
      <source>{what}: {value} is outside {range}; set to {kept}</source>
      <translation>{what}: {value}은(는) {range} 밖입니다. {kept}(으)로 맞췄습니다</translation>
    </message>
  </context>
</TS>
