openapi: 3.1.0
info:
  title: chainsight
  version: 0.1.0
  summary: From a photo of a modular robot to its kinematic model.
  description: |
    The inventory of module types (with their full geometry) and fabricated modules (serials)
    with the AprilTags stuck on them.

    Units: metres, radians, kilograms. Frame conventions are in `docs/kinematics.md`.

    Errors are `application/problem+json` (RFC 9457). The `type` member is one of the
    relative URIs listed under `ProblemType`, stable across versions.

    Keys: every request but the probes and this document names an API key, as `X-API-Key`
    or `Authorization: Bearer`. Roles: `reader` may GET everything and describe robots;
    `operator` also identifies, scans and edits camera profiles; `inventory` also edits
    modules and module types; `admin` may do everything, keys included. A missing, unknown
    or revoked key is 401, a role that does not allow the request 403, a key past its rate
    429 with `Retry-After`. Identifications and scans are visible to the key that made them
    and to `reader` and `admin` keys; to other keys they do not exist (404). With no key made
    yet and listening on loopback the service runs open (no key needed) until the first is
    made.

    Concurrency: every stored module and module type has a `version`, sent as the `ETag`
    `"<version>"`. Writes that change an existing resource need `If-Match: "<version>"`
    (or, for modules, `version` in the body); a stale one gets 412, a missing one 428.
  license:
    name: MIT OR Apache-2.0
servers:
  - url: http://127.0.0.1:8080
security:
  - ApiKey: []
  - Bearer: []
tags:
  - name: health
  - name: module-types
  - name: modules
  - name: tags
  - name: robots
  - name: labels
  - name: detections
  - name: cameras
  - name: scans
  - name: identify
  - name: keys
  - name: audit
paths:
  /healthz:
    get:
      tags: [health]
      operationId: live
      security: []
      summary: Liveness probe
      responses:
        "200":
          description: The process serves requests.
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/Health"
  /readyz:
    get:
      tags: [health]
      operationId: ready
      security: []
      summary: Readiness probe (the database answers)
      responses:
        "200":
          description: Ready.
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/Health"
        "503":
          $ref: "#/components/responses/Problem"
  /openapi.yaml:
    get:
      tags: [health]
      operationId: openapi
      security: []
      summary: This document
      responses:
        "200":
          description: The OpenAPI document.
          content:
            application/yaml:
              schema:
                type: string
  /v1/access:
    get:
      tags: [keys]
      operationId: access
      security: []
      summary: Whether a key is needed, and which key this request names
      description: |
        Public and never a 401: `keys_required` is false only while the service runs open
        (no key made yet, listening on loopback); `key` is the key the request sends
        (`X-API-Key` or `Authorization: Bearer`), or null when it sends none or one the
        service does not know (or has revoked). The web app asks here before anything else.
      responses:
        "200":
          description: Access.
          content:
            application/json:
              schema:
                type: object
                additionalProperties: false
                required: [keys_required, key]
                properties:
                  keys_required:
                    type: boolean
                  key:
                    oneOf:
                      - type: "null"
                      - type: object
                        additionalProperties: false
                        required: [name, role]
                        properties:
                          name:
                            type: string
                          role:
                            $ref: "#/components/schemas/Role"
        "503":
          $ref: "#/components/responses/Problem"
  /v1/module-types:
    get:
      tags: [module-types]
      operationId: listModuleTypes
      summary: List module types with their full geometry
      responses:
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "503":
          $ref: "#/components/responses/Problem"
        "200":
          description: Every module type, ordered by code.
          content:
            application/json:
              schema:
                type: object
                additionalProperties: false
                required: [items]
                properties:
                  items:
                    type: array
                    items:
                      $ref: "#/components/schemas/ModuleType"
    post:
      tags: [module-types]
      operationId: createModuleType
      summary: Create a module type
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: "#/components/schemas/ModuleTypeSpec"
      responses:
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "503":
          $ref: "#/components/responses/Problem"
        "201":
          description: Created.
          headers:
            ETag:
              $ref: "#/components/headers/ETag"
            Location:
              $ref: "#/components/headers/Location"
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/ModuleType"
        "400":
          $ref: "#/components/responses/Problem"
        "409":
          $ref: "#/components/responses/Problem"
        "413":
          $ref: "#/components/responses/Problem"
        "415":
          $ref: "#/components/responses/Problem"
        "422":
          $ref: "#/components/responses/Problem"
  /v1/module-types/{code}:
    parameters:
      - $ref: "#/components/parameters/TypeCode"
    get:
      tags: [module-types]
      operationId: getModuleType
      summary: One module type with its full geometry
      responses:
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "503":
          $ref: "#/components/responses/Problem"
        "200":
          description: The module type.
          headers:
            ETag:
              $ref: "#/components/headers/ETag"
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/ModuleType"
        "404":
          $ref: "#/components/responses/Problem"
    put:
      tags: [module-types]
      operationId: replaceModuleType
      summary: Replace a module type
      description: |
        Needs `If-Match`. Tag slots that have tags assigned cannot be removed (409).
      parameters:
        - $ref: "#/components/parameters/IfMatch"
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: "#/components/schemas/ModuleTypeSpec"
      responses:
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "503":
          $ref: "#/components/responses/Problem"
        "200":
          description: Replaced.
          headers:
            ETag:
              $ref: "#/components/headers/ETag"
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/ModuleType"
        "400":
          $ref: "#/components/responses/Problem"
        "404":
          $ref: "#/components/responses/Problem"
        "409":
          $ref: "#/components/responses/Problem"
        "412":
          $ref: "#/components/responses/Problem"
        "415":
          $ref: "#/components/responses/Problem"
        "422":
          $ref: "#/components/responses/Problem"
        "428":
          $ref: "#/components/responses/Problem"
    delete:
      tags: [module-types]
      operationId: deleteModuleType
      summary: Delete a module type no serial uses
      parameters:
        - $ref: "#/components/parameters/IfMatchOptional"
      responses:
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "503":
          $ref: "#/components/responses/Problem"
        "204":
          description: Deleted.
        "404":
          $ref: "#/components/responses/Problem"
        "409":
          $ref: "#/components/responses/Problem"
        "412":
          $ref: "#/components/responses/Problem"
  /v1/modules:
    get:
      tags: [modules]
      operationId: listModules
      summary: List modules, oldest first, with filters and cursor pagination
      parameters:
        - name: type
          in: query
          description: Only modules of this type code.
          schema:
            type: string
        - name: status
          in: query
          schema:
            $ref: "#/components/schemas/Status"
        - name: limit
          in: query
          description: Page size (default 50).
          schema:
            type: integer
            minimum: 1
            maximum: 500
        - name: cursor
          in: query
          description: The `next_cursor` of the previous page.
          schema:
            type: string
      responses:
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "503":
          $ref: "#/components/responses/Problem"
        "200":
          description: One page.
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/ModulePage"
        "400":
          $ref: "#/components/responses/Problem"
    post:
      tags: [modules]
      operationId: createModule
      summary: Register a fabricated module and assign its tags
      description: |
        Every tag slot of the type gets a tag: the ID given in `tags`, or else the lowest free
        ID of the family. All or nothing: on any error nothing is stored.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: "#/components/schemas/NewModule"
      responses:
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "503":
          $ref: "#/components/responses/Problem"
        "201":
          description: Created.
          headers:
            ETag:
              $ref: "#/components/headers/ETag"
            Location:
              $ref: "#/components/headers/Location"
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/Module"
        "400":
          $ref: "#/components/responses/Problem"
        "409":
          $ref: "#/components/responses/Problem"
        "413":
          $ref: "#/components/responses/Problem"
        "415":
          $ref: "#/components/responses/Problem"
        "422":
          $ref: "#/components/responses/Problem"
  /v1/modules/{serial}:
    parameters:
      - $ref: "#/components/parameters/Serial"
    get:
      tags: [modules]
      operationId: getModule
      summary: One module with its tags
      responses:
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "503":
          $ref: "#/components/responses/Problem"
        "200":
          description: The module.
          headers:
            ETag:
              $ref: "#/components/headers/ETag"
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/Module"
        "404":
          $ref: "#/components/responses/Problem"
    patch:
      tags: [modules]
      operationId: updateModule
      summary: Change a module's bus ID, status or notes
      description: Needs `If-Match` or `version` in the body.
      parameters:
        - $ref: "#/components/parameters/IfMatchOptional"
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: "#/components/schemas/ModulePatch"
          application/merge-patch+json:
            schema:
              $ref: "#/components/schemas/ModulePatch"
      responses:
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "503":
          $ref: "#/components/responses/Problem"
        "200":
          description: Updated.
          headers:
            ETag:
              $ref: "#/components/headers/ETag"
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/Module"
        "400":
          $ref: "#/components/responses/Problem"
        "404":
          $ref: "#/components/responses/Problem"
        "409":
          $ref: "#/components/responses/Problem"
        "412":
          $ref: "#/components/responses/Problem"
        "415":
          $ref: "#/components/responses/Problem"
        "422":
          $ref: "#/components/responses/Problem"
        "428":
          $ref: "#/components/responses/Problem"
    delete:
      tags: [modules]
      operationId: deleteModule
      summary: Delete a module and free its tag IDs
      parameters:
        - $ref: "#/components/parameters/IfMatchOptional"
      responses:
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "503":
          $ref: "#/components/responses/Problem"
        "204":
          description: Deleted.
        "400":
          $ref: "#/components/responses/Problem"
        "404":
          $ref: "#/components/responses/Problem"
        "412":
          $ref: "#/components/responses/Problem"
  /v1/modules/{serial}/retire:
    parameters:
      - $ref: "#/components/parameters/Serial"
    post:
      tags: [modules]
      operationId: retireModule
      summary: Mark a module retired (its tags stay assigned)
      parameters:
        - $ref: "#/components/parameters/IfMatchOptional"
      responses:
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "503":
          $ref: "#/components/responses/Problem"
        "200":
          description: Retired.
          headers:
            ETag:
              $ref: "#/components/headers/ETag"
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/Module"
        "400":
          $ref: "#/components/responses/Problem"
        "404":
          $ref: "#/components/responses/Problem"
        "412":
          $ref: "#/components/responses/Problem"
  /v1/modules/{serial}/labels.svg:
    parameters:
      - $ref: "#/components/parameters/Serial"
    get:
      tags: [labels]
      operationId: moduleLabels
      summary: Print-ready labels for every tag of one module
      description: |
        An SVG in millimetres (A4 wide): each tag with its white quiet border, its black square
        exactly the slot's size when printed at 100 %, the serial, slot, family and ID beside
        it, and crop marks at its corners.
      responses:
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "503":
          $ref: "#/components/responses/Problem"
        "200":
          description: The label sheet.
          content:
            image/svg+xml:
              schema:
                type: string
        "404":
          $ref: "#/components/responses/Problem"
  /v1/labels.svg:
    get:
      tags: [labels]
      operationId: labelSheet
      summary: One label sheet for several modules
      parameters:
        - name: serials
          in: query
          required: true
          description: Comma-separated serials (1 to 200).
          schema:
            type: string
          example: T-001,T-002,I-001
      responses:
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "503":
          $ref: "#/components/responses/Problem"
        "200":
          description: The label sheet.
          content:
            image/svg+xml:
              schema:
                type: string
        "400":
          $ref: "#/components/responses/Problem"
        "404":
          $ref: "#/components/responses/Problem"
  /v1/tags/{family}/{tag_id}:
    get:
      tags: [tags]
      operationId: lookupTag
      summary: Which module, type and slot a tag belongs to
      parameters:
        - name: family
          in: path
          required: true
          schema:
            type: string
          example: tag36h11
        - name: tag_id
          in: path
          required: true
          schema:
            type: integer
            minimum: 0
      responses:
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "503":
          $ref: "#/components/responses/Problem"
        "200":
          description: The tag's module and slot.
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/TagLookup"
        "400":
          $ref: "#/components/responses/Problem"
        "404":
          $ref: "#/components/responses/Problem"
  /v1/robots/describe:
    post:
      tags: [robots]
      operationId: describeRobot
      summary: Validate an assembly and describe it as JSON, URDF or Xacro
      description: |
        Give the assembly as a chain string in the paper's notation (`chain`) or in JSON form
        (`modules`). The notation, with chainsight's extensions:

            chain  := module ( "-" chain | branch+ )?
            branch := "[" ( port ":" )? chain "]"
            module := code "'"? angle? ( "{" serial "}" )?
            angle  := digits | "(" "-" digits ")"

        `T'` is an inverted install, the base module has no angle, an omitted angle is 0, and a
        module with several children lists each as a branch naming the parent's port
        (`Hub0[output:T0-G0][side:T90-G0]`). The answer's `chain` is canonical: every angle
        written, in (−180, 180], ports written only where a module has several children.
        Serials, given in the chain or in `serials`, must exist in the inventory with the type
        the chain says; their bus IDs are carried into the output.
      parameters:
        - name: format
          in: query
          description: "`json` (default), `urdf` or `xacro`. Without it, `Accept: application/xml` gives URDF."
          schema:
            type: string
            enum: [json, urdf, xacro]
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: "#/components/schemas/DescribeRequest"
      responses:
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "503":
          $ref: "#/components/responses/Problem"
        "200":
          description: The validated model.
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/RobotDescription"
            application/xml:
              schema:
                type: string
                description: The URDF or Xacro document.
        "400":
          $ref: "#/components/responses/Problem"
        "413":
          $ref: "#/components/responses/Problem"
        "415":
          $ref: "#/components/responses/Problem"
        "422":
          $ref: "#/components/responses/Problem"
  /v1/cameras:
    get:
      tags: [cameras]
      operationId: listCameras
      summary: Stored camera profiles
      responses:
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "503":
          $ref: "#/components/responses/Problem"
        "200":
          description: Every profile, by name.
          content:
            application/json:
              schema:
                type: object
                additionalProperties: false
                required: [items]
                properties:
                  items:
                    type: array
                    items:
                      $ref: "#/components/schemas/CameraRecord"
    post:
      tags: [cameras]
      operationId: createCamera
      summary: Store a camera profile
      description: |
        Intrinsics for images of `width` × `height` as stored (sensor orientation). A
        detection with `camera=<name>` uses them, scaled for an image of the same shape.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: "#/components/schemas/CameraProfile"
      responses:
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "503":
          $ref: "#/components/responses/Problem"
        "201":
          description: Created.
          headers:
            ETag:
              $ref: "#/components/headers/ETag"
            Location:
              $ref: "#/components/headers/Location"
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/CameraRecord"
        "400":
          $ref: "#/components/responses/Problem"
        "409":
          $ref: "#/components/responses/Problem"
        "415":
          $ref: "#/components/responses/Problem"
        "422":
          $ref: "#/components/responses/Problem"
  /v1/cameras/{name}:
    parameters:
      - name: name
        in: path
        required: true
        schema:
          type: string
    get:
      tags: [cameras]
      operationId: getCamera
      summary: One camera profile
      responses:
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "503":
          $ref: "#/components/responses/Problem"
        "200":
          description: The profile.
          headers:
            ETag:
              $ref: "#/components/headers/ETag"
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/CameraRecord"
        "404":
          $ref: "#/components/responses/Problem"
    put:
      tags: [cameras]
      operationId: replaceCamera
      summary: Replace a camera profile (needs If-Match)
      parameters:
        - $ref: "#/components/parameters/IfMatch"
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: "#/components/schemas/CameraProfile"
      responses:
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "503":
          $ref: "#/components/responses/Problem"
        "200":
          description: Replaced.
          headers:
            ETag:
              $ref: "#/components/headers/ETag"
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/CameraRecord"
        "400":
          $ref: "#/components/responses/Problem"
        "404":
          $ref: "#/components/responses/Problem"
        "412":
          $ref: "#/components/responses/Problem"
        "415":
          $ref: "#/components/responses/Problem"
        "422":
          $ref: "#/components/responses/Problem"
        "428":
          $ref: "#/components/responses/Problem"
    delete:
      tags: [cameras]
      operationId: deleteCamera
      summary: Delete a camera profile
      parameters:
        - $ref: "#/components/parameters/IfMatchOptional"
      responses:
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "503":
          $ref: "#/components/responses/Problem"
        "204":
          description: Deleted.
        "400":
          $ref: "#/components/responses/Problem"
        "404":
          $ref: "#/components/responses/Problem"
        "412":
          $ref: "#/components/responses/Problem"
  /v1/detections:
    post:
      tags: [detections]
      operationId: detectTags
      summary: Tags in a photo, looked up in the inventory, and the pose of every link they are on
      description: |
        Send the image as the body (`image/jpeg` or `image/png`, options as query parameters),
        or as `multipart/form-data` with an `image` part and an optional `options` part (JSON,
        the same names as the query parameters, `DetectionOptions`).

        Camera intrinsics (`fx`, `fy`, `cx`, `cy`, distortion `k1 k2 p1 p2 k3`) are those of
        the image as stored; chainsight turns the image upright by its EXIF orientation and the
        camera with it. Without intrinsics, a JPEG whose EXIF gives the 35 mm focal length gets
        an estimated camera (flagged `estimate`); otherwise the answer has the tags but no
        poses, and `poses_unavailable` says why.

        Corners are pixels of the upright image, the centre of the top-left pixel at
        (0.5, 0.5), in the order bottom-left, bottom-right, top-right, top-left of the upright
        tag. Link poses are in the camera frame (x right, y down, z forward), metres and URDF
        roll-pitch-yaw.
      parameters:
        - name: fx
          in: query
          schema:
            type: number
        - name: fy
          in: query
          schema:
            type: number
        - name: cx
          in: query
          schema:
            type: number
        - name: cy
          in: query
          schema:
            type: number
        - name: k1
          in: query
          schema:
            type: number
        - name: k2
          in: query
          schema:
            type: number
        - name: p1
          in: query
          schema:
            type: number
        - name: p2
          in: query
          schema:
            type: number
        - name: k3
          in: query
          schema:
            type: number
        - name: camera
          in: query
          description: A stored camera profile, used when no intrinsics are given.
          schema:
            type: string
        - name: family
          in: query
          schema:
            type: string
            default: tag36h11
        - name: decimate
          in: query
          description: |
            Quad detection on an image this many times smaller (1 = full resolution). Without
            it, chosen from the tags found (see `DetectionPasses`).
          schema:
            type: number
            minimum: 1
            maximum: 8
        - name: sigma
          in: query
          schema:
            type: number
        - name: refine_edges
          in: query
          schema:
            type: boolean
        - name: sharpening
          in: query
          schema:
            type: number
        - name: max_hamming
          in: query
          schema:
            type: integer
      requestBody:
        required: true
        content:
          image/jpeg:
            schema:
              type: string
              format: binary
          image/png:
            schema:
              type: string
              format: binary
          multipart/form-data:
            schema:
              type: object
              required: [image]
              properties:
                image:
                  type: string
                  format: binary
                options:
                  $ref: "#/components/schemas/DetectionOptions"
      responses:
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "200":
          description: What was found.
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/DetectionAnswer"
        "400":
          $ref: "#/components/responses/Problem"
        "413":
          $ref: "#/components/responses/Problem"
        "415":
          $ref: "#/components/responses/Problem"
        "422":
          $ref: "#/components/responses/Problem"
        "503":
          description: Busy (with `Retry-After`) or past the job deadline.
          headers:
            Retry-After:
              schema:
                type: integer
          content:
            application/problem+json:
              schema:
                $ref: "#/components/schemas/Problem"
  /v1/identify:
    post:
      tags: [identify]
      operationId: identify
      summary: The kinematic chain, joint angles and URDF of the robot in a photo
      description: |
        The same request forms and camera options as `/v1/detections` (`IdentifyOptions` in a
        multipart `options` part). The photo runs through intake, detection, inventory lookup,
        link poses, the chain search and a chain-wide refinement on a worker thread.

        Several photos of one robot (several multipart `image` parts, the same options and
        camera for all) are identified together: the robot stands still, the camera moves.
        Each photo's camera is placed through the module links it shares with the others
        (`photos[].registration`): every shared link proposes a camera pose and the one most
        shared links agree with wins, so one badly seen link cannot drag a photo. A photo where
        two or more shared links do not fit (the robot moved, or the photo is misread) is
        `moved` and left out, one that shares no link is `unconnected` and left out; neither is
        averaged in. The chain search then runs on what all used photos show, and the
        refinement solves the base pose, every joint angle and every photo's camera pose at
        once against every tag corner of every photo, so a joint one photo leaves open is
        settled when another shows the link beyond it. Poses are in the camera frame of
        `reference_photo`.

        `status` is `complete` (every detected module placed in one tree, every connection
        within tolerance, no other tree close, and the robot known to end there: no free port
        at an end of the tree, or `expect`/`expect_modules` met), `partial` (a module is
        unattached: see `unattached` and `gaps`; an end is open: see `open_ends`; or the
        expectation is not met: see `expectation`; the refined chain is over 3 px RMS from
        the corners; or a joint reads past its limits by more than three σ, see `warnings`), or `ambiguous` (a second tree costs at most `ambiguity_margin` more, or a
        lone module could stand either way up; it is under `alternative`; joints the two
        readings disagree on are not `determined`).

        The base: `base` names it; otherwise, among the modules that can be the base of the
        tree seen, one that is not a tool, then one standing upright on its input, then the
        reading with the fewest inverted modules, then the smallest serial. Every reading of a
        chain explains the image equally well, so this is a convention: the flange such a base
        stands on is then an open end (a module the photo does not show may be below it), and
        the answer is `complete` only with `base` or a met `expect`.

        Joint angles come with σ; one the image does not fix (nothing seen beyond it) has
        `determined: false` and a null value. Poses of `camera_pose` and `base_pose` are in the
        camera frame; `links` poses in the robot's base frame.

        Every identification is stored (`/v1/identifications/{id}`, the ID is the answer's `id`
        and the `Location` header). A failed one is stored too, with its problem.
        `Prefer: respond-async` or `async=true` answers 202 at once with the record; poll its
        URL until `state` is `done` or `failed`. With `Idempotency-Key`, the same key with the
        same photo and options (the multipart boundary and the answer mode do not count)
        returns the first identification instead of running again; the same key with another
        photo or options is a 422 `/problems/idempotency-key-reused`. A refused request (400,
        415, 503 busy) stores nothing.
      parameters:
        - name: Prefer
          in: header
          description: "`respond-async` for a 202 answer at once (RFC 7240)."
          schema:
            type: string
          example: respond-async
        - name: Idempotency-Key
          in: header
          description: 1 to 255 visible ASCII characters chosen by the client.
          schema:
            type: string
        - name: async
          in: query
          description: "The same as `Prefer: respond-async`."
          schema:
            type: boolean
            default: false
        - name: fx
          in: query
          schema:
            type: number
        - name: fy
          in: query
          schema:
            type: number
        - name: cx
          in: query
          schema:
            type: number
        - name: cy
          in: query
          schema:
            type: number
        - name: k1
          in: query
          schema:
            type: number
        - name: k2
          in: query
          schema:
            type: number
        - name: p1
          in: query
          schema:
            type: number
        - name: p2
          in: query
          schema:
            type: number
        - name: k3
          in: query
          schema:
            type: number
        - name: camera
          in: query
          description: A stored camera profile, used when no intrinsics are given.
          schema:
            type: string
        - name: family
          in: query
          schema:
            type: string
            default: tag36h11
        - name: decimate
          in: query
          description: |
            Quad detection on an image this many times smaller (1 = full resolution). Without
            it, chosen from the tags found (see `DetectionPasses`).
          schema:
            type: number
            minimum: 1
            maximum: 8
        - name: sigma
          in: query
          schema:
            type: number
        - name: refine_edges
          in: query
          schema:
            type: boolean
        - name: sharpening
          in: query
          schema:
            type: number
        - name: max_hamming
          in: query
          schema:
            type: integer
        - name: base
          in: query
          description: The serial of the base module (for a biped, which foot stands).
          schema:
            type: string
        - name: urdf
          in: query
          description: Include the URDF.
          schema:
            type: boolean
            default: true
        - name: xacro
          in: query
          description: Include the Xacro.
          schema:
            type: boolean
            default: false
        - name: max_edge_cost
          in: query
          description: Connections costing more than this (Eq. 3, tolerance units squared) are not connections.
          schema:
            type: number
            default: 12
        - name: ambiguity_margin
          in: query
          description: A second tree within this cost of the best makes the answer `ambiguous`.
          schema:
            type: number
            default: 3
        - name: expect
          in: query
          description: |
            The serials the robot is made of, comma-separated. The answer is `complete` only
            when exactly these are placed in one tree; `expectation` names the missing and the
            extra ones. Without `expect` or `expect_modules`, a free port at an end of the tree
            (`open_ends`) makes the answer `partial`: the photo cannot show that nothing sits there.
          schema:
            type: string
          example: I-001,T-001,T-002,A-001,t-001,i-001,g-001
        - name: expect_modules
          in: query
          description: The number of modules the robot is made of (instead of `expect`).
          schema:
            type: integer
            minimum: 1
      requestBody:
        required: true
        content:
          image/jpeg:
            schema:
              type: string
              format: binary
          image/png:
            schema:
              type: string
              format: binary
          multipart/form-data:
            schema:
              type: object
              required: [image]
              properties:
                image:
                  description: |
                    One photo, or several `image` parts: photos of one robot standing still
                    while the camera moves, identified together (see the description). At most
                    `CHAINSIGHT_MAX_PHOTOS` (default 8, else 413); the body limit holds for all
                    of them together.
                  oneOf:
                    - type: string
                      format: binary
                    - type: array
                      items:
                        type: string
                        format: binary
                options:
                  $ref: "#/components/schemas/IdentifyOptions"
            encoding:
              image:
                contentType: image/jpeg, image/png
      responses:
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "200":
          description: The robot as the photos show it.
          headers:
            Location:
              $ref: "#/components/headers/Location"
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/IdentifyAnswer"
        "202":
          description: Accepted (asynchronous mode, or a repeat of an unfinished request); poll `Location`.
          headers:
            Location:
              $ref: "#/components/headers/Location"
            Retry-After:
              schema:
                type: integer
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/IdentificationRecord"
        "500":
          $ref: "#/components/responses/Problem"
        "400":
          $ref: "#/components/responses/Problem"
        "413":
          $ref: "#/components/responses/Problem"
        "415":
          $ref: "#/components/responses/Problem"
        "422":
          $ref: "#/components/responses/Problem"
        "503":
          description: Busy (with `Retry-After`) or past the job deadline.
          headers:
            Retry-After:
              schema:
                type: integer
          content:
            application/problem+json:
              schema:
                $ref: "#/components/schemas/Problem"
  /v1/keys:
    get:
      tags: [keys]
      operationId: listKeys
      summary: Every API key (names, roles, dates; never the secrets). Admin only.
      responses:
        "200":
          description: The keys, by name.
          content:
            application/json:
              schema:
                type: object
                additionalProperties: false
                required: [items]
                properties:
                  items:
                    type: array
                    items:
                      $ref: "#/components/schemas/ApiKey"
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "503":
          $ref: "#/components/responses/Problem"
    post:
      tags: [keys]
      operationId: createKey
      summary: Make an API key; the answer holds its secret, shown this once. Admin only.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              additionalProperties: false
              required: [name, role]
              properties:
                name:
                  type: string
                  pattern: "^[A-Za-z0-9][A-Za-z0-9._-]{0,63}$"
                role:
                  $ref: "#/components/schemas/Role"
      responses:
        "201":
          description: The key, with its secret in `key`.
          content:
            application/json:
              schema:
                type: object
                additionalProperties: false
                required: [name, role, created_at, revoked_at, key]
                properties:
                  name:
                    type: string
                  role:
                    $ref: "#/components/schemas/Role"
                  created_at:
                    type: string
                  revoked_at:
                    type: "null"
                  key:
                    type: string
                    description: The secret; send it as `X-API-Key`. Not shown again.
        "400":
          $ref: "#/components/responses/Problem"
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "409":
          $ref: "#/components/responses/Problem"
        "413":
          $ref: "#/components/responses/Problem"
        "415":
          $ref: "#/components/responses/Problem"
        "422":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "503":
          $ref: "#/components/responses/Problem"
  /v1/keys/{name}:
    parameters:
      - name: name
        in: path
        required: true
        schema:
          type: string
    delete:
      tags: [keys]
      operationId: revokeKey
      summary: Revoke a key (it stays listed with `revoked_at`). Admin only.
      responses:
        "204":
          description: Revoked.
        "400":
          $ref: "#/components/responses/Problem"
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "404":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "503":
          $ref: "#/components/responses/Problem"
  /v1/audit:
    get:
      tags: [audit]
      operationId: listAudit
      summary: Who wrote what to the inventory, the camera profiles and the keys, newest first
      parameters:
        - name: key
          in: query
          description: Writes by this key.
          schema:
            type: string
        - name: resource
          in: query
          description: Writes to this resource or below it, e.g. `/v1/modules/T-001`.
          schema:
            type: string
        - name: action
          in: query
          description: e.g. `module.create`, `module.update`, `module_type.replace`, `key.revoke`.
          schema:
            type: string
        - name: since
          in: query
          schema:
            type: string
        - name: until
          in: query
          schema:
            type: string
        - name: limit
          in: query
          schema:
            type: integer
            minimum: 1
            maximum: 500
        - name: cursor
          in: query
          schema:
            type: string
      responses:
        "200":
          description: One page of the audit trail.
          content:
            application/json:
              schema:
                type: object
                additionalProperties: false
                required: [items, next_cursor]
                properties:
                  items:
                    type: array
                    items:
                      $ref: "#/components/schemas/AuditEntry"
                  next_cursor:
                    type: [string, "null"]
        "400":
          $ref: "#/components/responses/Problem"
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "503":
          $ref: "#/components/responses/Problem"
  /v1/identifications:
    get:
      tags: [identify]
      operationId: listIdentifications
      summary: Stored identifications, newest first
      parameters:
        - name: since
          in: query
          description: Created at or after this time (ISO 8601, e.g. `2026-12-14T08:00:00Z`).
          schema:
            type: string
        - name: until
          in: query
          description: Created before this time (ISO 8601).
          schema:
            type: string
        - name: state
          in: query
          schema:
            type: string
            enum: [queued, running, done, failed]
        - name: status
          in: query
          schema:
            type: string
            enum: [complete, partial, ambiguous]
        - name: serial
          in: query
          description: Only identifications that placed this module.
          schema:
            type: string
        - name: limit
          in: query
          schema:
            type: integer
            minimum: 1
            maximum: 500
        - name: cursor
          in: query
          description: "`next_cursor` of the previous page."
          schema:
            type: string
      responses:
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "503":
          $ref: "#/components/responses/Problem"
        "200":
          description: One page.
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/IdentificationPage"
        "400":
          $ref: "#/components/responses/Problem"
  /v1/scans:
    post:
      tags: [scans]
      operationId: createScan
      summary: Start a scan of one robot, photographed one photo at a time
      description: |
        The body is the scan's options (`IdentifyOptions` without `async`): its camera (each
        photo may carry its own instead), `base`, `expect`/`expect_modules`, detector and
        tolerance settings. Add photos with `POST /v1/scans/{id}/photos`; after each the scan's
        `result` is the robot as all photos so far show it (see `/v1/identify` with several
        photos), with `result.next_photo` saying where to take the next one from. Close it to
        make an identification record. Photos are kept in the database while the scan is open.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: "#/components/schemas/IdentifyOptions"
      responses:
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "503":
          $ref: "#/components/responses/Problem"
        "201":
          description: The new scan, open, without photos.
          headers:
            Location:
              $ref: "#/components/headers/Location"
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/Scan"
        "400":
          $ref: "#/components/responses/Problem"
        "415":
          $ref: "#/components/responses/Problem"
        "422":
          $ref: "#/components/responses/Problem"
  /v1/scans/{id}:
    parameters:
      - $ref: "#/components/parameters/ScanId"
    get:
      tags: [scans]
      operationId: getScan
      summary: A scan, its photo count and its answer for all photos so far
      responses:
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "503":
          $ref: "#/components/responses/Problem"
        "200":
          description: The scan.
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/Scan"
        "404":
          $ref: "#/components/responses/Problem"
  /v1/scans/{id}/photos:
    parameters:
      - $ref: "#/components/parameters/ScanId"
    post:
      tags: [scans]
      operationId: addScanPhoto
      summary: Add a photo to a scan and get the robot as all photos so far show it
      description: |
        One photo, as `/v1/identify` takes it (raw body with options in the query, or
        multipart with one `image` and a JSON `options` part); its options may only be its
        own camera (`fx` … `k3`, or `camera`), used instead of the scan's. The photo is
        identified with every photo before it on a worker. It is added only if it fits: a
        photo that shares no module link with the others, shows none, or whose shared links do
        not fit where the others put them (another robot, or the robot moved) is a 422
        `/problems/photo-does-not-fit`, and the scan is left as it was. A closed scan is a 409;
        more than `CHAINSIGHT_MAX_PHOTOS` photos a 413. With `Idempotency-Key`, the same key
        and photo again adds nothing and answers the scan as it stands; the same key with
        another photo is a 422 `/problems/idempotency-key-reused`.
      parameters:
        - name: Idempotency-Key
          in: header
          description: 1 to 255 visible ASCII characters chosen by the client.
          schema:
            type: string
      requestBody:
        required: true
        content:
          image/jpeg:
            schema:
              type: string
              format: binary
          image/png:
            schema:
              type: string
              format: binary
          multipart/form-data:
            schema:
              type: object
              required: [image]
              properties:
                image:
                  type: string
                  format: binary
                options:
                  $ref: "#/components/schemas/IdentifyOptions"
      responses:
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "200":
          description: The scan with its new answer.
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/Scan"
        "400":
          $ref: "#/components/responses/Problem"
        "404":
          $ref: "#/components/responses/Problem"
        "409":
          $ref: "#/components/responses/Problem"
        "413":
          $ref: "#/components/responses/Problem"
        "415":
          $ref: "#/components/responses/Problem"
        "422":
          $ref: "#/components/responses/Problem"
        "503":
          $ref: "#/components/responses/Problem"
  /v1/scans/{id}/close:
    parameters:
      - $ref: "#/components/parameters/ScanId"
    post:
      tags: [scans]
      operationId: closeScan
      summary: Close a scan; its photos and last answer become an identification record
      description: |
        The record (`links.identification`) is like any other: in the history, with `/urdf`,
        `/xacro` and an overlay per photo (`?photo=k`). A scan without photos is a 409
        `/problems/not-ready`; a closed scan a 409 `/problems/conflict`.
      responses:
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "503":
          $ref: "#/components/responses/Problem"
        "200":
          description: The closed scan.
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/Scan"
        "404":
          $ref: "#/components/responses/Problem"
        "409":
          $ref: "#/components/responses/Problem"
  /v1/scans/{id}/overlay.png:
    parameters:
      - $ref: "#/components/parameters/ScanId"
    get:
      tags: [scans]
      operationId: getScanOverlay
      summary: A photo of an open scan with the scan's current answer drawn on it
      description: |
        As an identification's overlay (`photo` picks one, from 0), drawn from the scan's
        latest answer. A photo the scan does not have is a 404; a closed scan's photos belong
        to its identification: 410, whose detail names its overlay.
      parameters:
        - name: photo
          in: query
          schema:
            type: integer
            minimum: 0
            default: 0
        - name: max_side
          in: query
          description: Scale the drawing down so its longer side is at most this many pixels (never up).
          schema:
            type: integer
            minimum: 16
            maximum: 65535
      responses:
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "200":
          description: PNG.
          content:
            image/png:
              schema:
                type: string
                format: binary
        "400":
          $ref: "#/components/responses/Problem"
        "404":
          $ref: "#/components/responses/Problem"
        "410":
          $ref: "#/components/responses/Problem"
        "503":
          $ref: "#/components/responses/Problem"
  /v1/identifications/{id}:
    parameters:
      - $ref: "#/components/parameters/IdentificationId"
    get:
      tags: [identify]
      operationId: getIdentification
      summary: One identification, its state and, when done, its answer
      responses:
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "503":
          $ref: "#/components/responses/Problem"
        "200":
          description: The record.
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/IdentificationRecord"
        "404":
          $ref: "#/components/responses/Problem"
  /v1/identifications/{id}/urdf:
    parameters:
      - $ref: "#/components/parameters/IdentificationId"
    get:
      tags: [identify]
      operationId: getIdentificationUrdf
      summary: The URDF of a finished identification (made whatever the request asked)
      responses:
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "503":
          $ref: "#/components/responses/Problem"
        "200":
          description: URDF.
          content:
            application/xml:
              schema:
                type: string
        "404":
          $ref: "#/components/responses/Problem"
        "409":
          $ref: "#/components/responses/Problem"
  /v1/identifications/{id}/xacro:
    parameters:
      - $ref: "#/components/parameters/IdentificationId"
    get:
      tags: [identify]
      operationId: getIdentificationXacro
      summary: The Xacro of a finished identification
      responses:
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "503":
          $ref: "#/components/responses/Problem"
        "200":
          description: Xacro.
          content:
            application/xml:
              schema:
                type: string
        "404":
          $ref: "#/components/responses/Problem"
        "409":
          $ref: "#/components/responses/Problem"
  /v1/identifications/{id}/overlay.png:
    parameters:
      - $ref: "#/components/parameters/IdentificationId"
    get:
      tags: [identify]
      operationId: getIdentificationOverlay
      summary: The stored photo with tags, module labels and the chain drawn on it
      description: |
        Drawn from the stored answer on the stored photo, upright, at the photo's size: tag
        outlines and IDs (green: used, red: rejected), each placed module's type and serial at
        the centre of its tags, the chain as amber lines from each module to its parent, and
        the chain string with its status in the top-left corner. Photos are kept
        `CHAINSIGHT_PHOTO_RETENTION_S` seconds (in the database); after that this is a 410.
        With several photos, `photo` picks one (from 0); a photo the identification does not
        have is a 404.
      parameters:
        - name: photo
          in: query
          schema:
            type: integer
            minimum: 0
            default: 0
        - name: max_side
          in: query
          description: Scale the drawing down so its longer side is at most this many pixels (never up).
          schema:
            type: integer
            minimum: 16
            maximum: 65535
      responses:
        "401":
          $ref: "#/components/responses/Problem"
        "403":
          $ref: "#/components/responses/Problem"
        "429":
          $ref: "#/components/responses/Problem"
        "200":
          description: PNG.
          content:
            image/png:
              schema:
                type: string
                format: binary
        "404":
          $ref: "#/components/responses/Problem"
        "409":
          $ref: "#/components/responses/Problem"
        "410":
          $ref: "#/components/responses/Problem"
        "503":
          $ref: "#/components/responses/Problem"
components:
  securitySchemes:
    ApiKey:
      type: apiKey
      in: header
      name: X-API-Key
    Bearer:
      type: http
      scheme: bearer
  parameters:
    TypeCode:
      name: code
      in: path
      required: true
      description: Module type code, case-sensitive (`T` and `t` differ).
      schema:
        type: string
    Serial:
      name: serial
      in: path
      required: true
      schema:
        type: string
    ScanId:
      name: id
      in: path
      required: true
      description: The scan's ID (a UUID, time-ordered).
      schema:
        type: string
    IdentificationId:
      name: id
      in: path
      required: true
      description: The identification's ID (a UUID, time-ordered).
      schema:
        type: string
    IfMatch:
      name: If-Match
      in: header
      required: true
      description: The ETag (`"<version>"`) the write is based on.
      schema:
        type: string
        example: '"1"'
    IfMatchOptional:
      name: If-Match
      in: header
      required: false
      description: When given, the write happens only if the stored version matches.
      schema:
        type: string
        example: '"1"'
  headers:
    ETag:
      description: The stored version, quoted.
      schema:
        type: string
    Location:
      description: URL of the created resource.
      schema:
        type: string
  responses:
    Problem:
      description: Problem details (RFC 9457).
      content:
        application/problem+json:
          schema:
            $ref: "#/components/schemas/Problem"
  schemas:
    Role:
      type: string
      enum: [reader, operator, inventory, admin]
    ApiKey:
      type: object
      additionalProperties: false
      required: [name, role, created_at, revoked_at]
      properties:
        name:
          type: string
        role:
          $ref: "#/components/schemas/Role"
        created_at:
          type: string
        revoked_at:
          type: [string, "null"]
    AuditEntry:
      type: object
      additionalProperties: false
      required: [seq, at, key, action, resource, detail]
      properties:
        seq:
          type: integer
        at:
          type: string
        key:
          description: The key that wrote; `null` while the service ran open, or from the CLI.
          type: [string, "null"]
        action:
          type: string
        resource:
          type: string
        detail:
          description: What changed (the new record, the fields sent, the versions).
          type: object
    Health:
      type: object
      additionalProperties: false
      required: [status]
      properties:
        status:
          type: string
          enum: [ok, ready]
    ProblemType:
      type: string
      description: |
        - `/problems/validation` (422): the body parsed but a field is wrong; see `errors`.
        - `/problems/malformed-body` (400): the body is not JSON.
        - `/problems/bad-query`, `/problems/bad-path`, `/problems/bad-header` (400).
        - `/problems/unsupported-media-type` (415), `/problems/payload-too-large` (413).
        - `/problems/unprocessable-image` (422): a JPEG or PNG that cannot be used (empty,
          truncated, corrupt, or more pixels than the limit; the numbers are in `detail`).
        - `/problems/not-found` (404): no such resource; `/problems/no-route` (404): no such URL.
        - `/problems/method-not-allowed` (405).
        - `/problems/conflict` (409): a unique or reference conflict; `field` names it.
        - `/problems/stale-version` (412): `current_version` is the stored one.
        - `/problems/precondition-required` (428): send `If-Match`.
        - `/problems/busy` (503): every worker is busy and the queue is full; `Retry-After`
          (and `retry_after`) says when to try again.
        - `/problems/deadline-exceeded` (503): the photo took longer than the job deadline.
        - `/problems/idempotency-key-reused` (422): an `Idempotency-Key` sent again with a
          different photo or options.
        - `/problems/not-ready` (409): the identification is not done, or placed no module.
        - `/problems/photo-expired` (410): the identification's photo is past its retention.
        - `/problems/photo-does-not-fit` (422): a scan's new photo shares no module link with
          its photos so far, or its shared links do not fit where those put them (another
          robot, or the robot moved); it is not added.
        - `/problems/unauthorized` (401): no API key, or an unknown or revoked one.
        - `/problems/forbidden` (403): the key's role does not allow this request.
        - `/problems/rate-limited` (429): the key is past its request rate; `Retry-After`
          (and `retry_after`) says when to try again.
        - `/problems/unavailable` (503), `/problems/internal` (500).
      enum:
        - /problems/validation
        - /problems/malformed-body
        - /problems/bad-query
        - /problems/bad-path
        - /problems/bad-header
        - /problems/unsupported-media-type
        - /problems/payload-too-large
        - /problems/unprocessable-image
        - /problems/not-found
        - /problems/no-route
        - /problems/method-not-allowed
        - /problems/conflict
        - /problems/stale-version
        - /problems/photo-does-not-fit
        - /problems/precondition-required
        - /problems/busy
        - /problems/deadline-exceeded
        - /problems/idempotency-key-reused
        - /problems/not-ready
        - /problems/photo-expired
        - /problems/unauthorized
        - /problems/forbidden
        - /problems/rate-limited
        - /problems/unavailable
        - /problems/internal
    Problem:
      type: object
      additionalProperties: false
      required: [type, title, status, detail]
      properties:
        type:
          $ref: "#/components/schemas/ProblemType"
        title:
          type: string
        status:
          type: integer
        detail:
          type: string
        errors:
          description: With `/problems/validation`, every bad field.
          type: array
          items:
            type: object
            additionalProperties: false
            required: [pointer, detail]
            properties:
              pointer:
                description: JSON Pointer (RFC 6901) into the request body.
                type: string
              detail:
                type: string
        field:
          description: With `/problems/conflict`, the request field at fault.
          type: string
        current_version:
          description: With `/problems/stale-version`, the stored version.
          type: integer
        retry_after:
          description: With `/problems/busy`, seconds to wait (also the `Retry-After` header).
          type: integer
    Vec3:
      type: array
      items:
        type: number
      minItems: 3
      maxItems: 3
    Pose:
      type: object
      description: Translation, then fixed-axis roll, pitch, yaw (as URDF's origin).
      additionalProperties: false
      required: [xyz, rpy]
      properties:
        xyz:
          $ref: "#/components/schemas/Vec3"
        rpy:
          $ref: "#/components/schemas/Vec3"
    Shape:
      oneOf:
        - type: object
          additionalProperties: false
          required: [box]
          properties:
            box:
              type: object
              additionalProperties: false
              required: [size]
              properties:
                size:
                  $ref: "#/components/schemas/Vec3"
        - type: object
          additionalProperties: false
          required: [cylinder]
          properties:
            cylinder:
              type: object
              description: Axis along the local z.
              additionalProperties: false
              required: [radius, length]
              properties:
                radius:
                  type: number
                length:
                  type: number
        - type: object
          additionalProperties: false
          required: [sphere]
          properties:
            sphere:
              type: object
              additionalProperties: false
              required: [radius]
              properties:
                radius:
                  type: number
    Link:
      type: object
      additionalProperties: false
      required: [name, inertial]
      properties:
        name:
          type: string
        inertial:
          type: object
          additionalProperties: false
          required: [mass, inertia]
          properties:
            mass:
              type: number
            origin:
              $ref: "#/components/schemas/Pose"
            inertia:
              type: object
              additionalProperties: false
              required: [ixx, iyy, izz]
              properties:
                ixx: { type: number }
                iyy: { type: number }
                izz: { type: number }
                ixy: { type: number }
                ixz: { type: number }
                iyz: { type: number }
        visuals:
          type: array
          items:
            type: object
            additionalProperties: false
            required: [shape]
            properties:
              origin:
                $ref: "#/components/schemas/Pose"
              shape:
                $ref: "#/components/schemas/Shape"
              color:
                type: array
                items:
                  type: number
                minItems: 4
                maxItems: 4
    Interface:
      type: object
      description: A mounting flange; z points base to tip for an upright install, x at pin hole 0.
      additionalProperties: false
      required: [link, origin, size]
      properties:
        link:
          type: string
        origin:
          $ref: "#/components/schemas/Pose"
        size:
          type: string
          description: Interface size class (`large`, `small` in the default catalog).
    Output:
      type: object
      additionalProperties: false
      required: [name, link, origin, size]
      properties:
        name:
          type: string
        link:
          type: string
        origin:
          $ref: "#/components/schemas/Pose"
        size:
          type: string
    Joint:
      type: object
      description: |
        Revolute joint. Both link frames sit on the axis and coincide at angle 0; `axis` is in
        the parent link's frame; `zero` is the angle at which the encoder reads 0.
      additionalProperties: false
      required: [parent, child, axis, lower, upper, velocity, effort]
      properties:
        parent:
          type: string
        child:
          type: string
        axis:
          $ref: "#/components/schemas/Vec3"
        zero:
          type: number
        lower:
          type: number
        upper:
          type: number
        velocity:
          type: number
        effort:
          type: number
    TagSlot:
      type: object
      description: |
        A tag's place on a link: origin at the tag centre, x right and y up as the tag reads
        upright, z out of the face. `size` is the edge of the black square, in metres.
      additionalProperties: false
      required: [name, link, origin, size]
      properties:
        name:
          type: string
        link:
          type: string
        origin:
          $ref: "#/components/schemas/Pose"
        size:
          type: number
    ModuleTypeFields:
      type: object
      required: [code, name, kind, links, input, tag_slots]
      properties:
        code:
          type: string
          pattern: "^[A-Za-z][A-Za-z_]{0,15}$"
        name:
          type: string
          minLength: 1
          maxLength: 200
        kind:
          type: string
          enum: [joint, tool, link, adapter]
        description:
          type: string
          maxLength: 2000
        links:
          type: array
          items:
            $ref: "#/components/schemas/Link"
        input:
          $ref: "#/components/schemas/Interface"
        outputs:
          type: array
          items:
            $ref: "#/components/schemas/Output"
        joint:
          $ref: "#/components/schemas/Joint"
        tool_frame:
          type: object
          additionalProperties: false
          required: [link, origin]
          properties:
            link:
              type: string
            origin:
              $ref: "#/components/schemas/Pose"
        tag_slots:
          type: array
          items:
            $ref: "#/components/schemas/TagSlot"
    ModuleTypeSpec:
      description: A module type as a client writes it.
      allOf:
        - $ref: "#/components/schemas/ModuleTypeFields"
      unevaluatedProperties: false
    ModuleType:
      description: A stored module type.
      allOf:
        - $ref: "#/components/schemas/ModuleTypeFields"
      unevaluatedProperties: false
      type: object
      required: [version, created_at, updated_at, outputs]
      properties:
        version:
          type: integer
        created_at:
          type: string
          format: date-time
        updated_at:
          type: string
          format: date-time
    Status:
      type: string
      enum: [active, damaged, retired]
    ModuleTag:
      type: object
      additionalProperties: false
      required: [family, tag_id, slot]
      properties:
        family:
          type: string
        tag_id:
          type: integer
          minimum: 0
        slot:
          type: string
    Module:
      type: object
      additionalProperties: false
      required: [serial, type, bus_id, status, notes, version, created_at, updated_at, tags]
      properties:
        serial:
          type: string
        type:
          type: string
        bus_id:
          description: Field-bus address, unique across the inventory.
          type: [integer, "null"]
        status:
          $ref: "#/components/schemas/Status"
        notes:
          type: string
        version:
          type: integer
        created_at:
          type: string
          format: date-time
        updated_at:
          type: string
          format: date-time
        tags:
          type: array
          items:
            $ref: "#/components/schemas/ModuleTag"
    NewModule:
      type: object
      additionalProperties: false
      required: [serial, type]
      properties:
        serial:
          type: string
          description: Starts with a letter or digit (never `.` or `..`).
          pattern: "^[A-Za-z0-9][A-Za-z0-9._-]{0,63}$"
        type:
          type: string
        bus_id:
          type: [integer, "null"]
          minimum: 0
        status:
          $ref: "#/components/schemas/Status"
        notes:
          type: string
          maxLength: 2000
        family:
          type: string
          default: tag36h11
        tags:
          description: Explicit tag IDs for some slots; the others get the lowest free IDs.
          type: array
          items:
            type: object
            additionalProperties: false
            required: [slot, tag_id]
            properties:
              slot:
                type: string
              tag_id:
                type: integer
                minimum: 0
    ModulePatch:
      type: object
      additionalProperties: false
      properties:
        bus_id:
          type: [integer, "null"]
        status:
          $ref: "#/components/schemas/Status"
        notes:
          type: string
          maxLength: 2000
        version:
          description: The version this edit is based on (alternative to `If-Match`).
          type: integer
    ModulePage:
      type: object
      additionalProperties: false
      required: [items, next_cursor]
      properties:
        items:
          type: array
          items:
            $ref: "#/components/schemas/Module"
        next_cursor:
          type: [string, "null"]
    TagLookup:
      type: object
      additionalProperties: false
      required: [family, tag_id, module, type, slot]
      properties:
        family:
          type: string
        tag_id:
          type: integer
        module:
          $ref: "#/components/schemas/Module"
        type:
          type: object
          additionalProperties: false
          required: [code, name, kind]
          properties:
            code:
              type: string
            name:
              type: string
            kind:
              type: string
              enum: [joint, tool, link, adapter]
        slot:
          $ref: "#/components/schemas/TagSlot"
    AssemblyModule:
      type: object
      additionalProperties: false
      required: [type]
      properties:
        type:
          type: string
        inverted:
          type: boolean
          default: false
        serial:
          type: string
        mount:
          description: Absent on the base module only.
          type: object
          additionalProperties: false
          required: [parent]
          properties:
            parent:
              description: Index of the parent module, earlier in the list.
              type: integer
              minimum: 0
            port:
              description: The parent's output port; by default its next free one.
              type: string
            angle:
              description: Connection angle in degrees.
              type: integer
              default: 0
    DescribeRequest:
      type: object
      additionalProperties: false
      properties:
        chain:
          type: string
          example: I-T0-T0-A-i0-t180-g90
        modules:
          type: array
          items:
            $ref: "#/components/schemas/AssemblyModule"
        joints:
          description: |
            Joint angles in radians: a list in the order of the joint modules in the canonical
            chain, or an object from joint name or serial to angle. Missing joints are 0.
          oneOf:
            - type: array
              items:
                type: number
            - type: object
              additionalProperties:
                type: number
        serials:
          description: One serial (or null) per module, in the order the modules are written.
          type: array
          items:
            type: [string, "null"]
        name:
          description: The URDF robot name (default `chainsight_robot`).
          type: string
          pattern: "^[A-Za-z0-9_-]{1,64}$"
    RobotDescription:
      type: object
      additionalProperties: false
      required: [name, chain, modules, joint_states, warnings]
      properties:
        name:
          type: string
        chain:
          description: The canonical chain string.
          type: string
        modules:
          type: array
          items:
            $ref: "#/components/schemas/ModuleDescription"
        joint_states:
          description: URDF joint name to angle in radians.
          type: object
          additionalProperties:
            type: number
        warnings:
          type: array
          items:
            type: string
    ModuleDescription:
      type: object
      additionalProperties: false
      required: [index, type, kind, inverted, serial, bus_id, parent, port, connection_angle, joint, links]
      properties:
        index:
          type: integer
        type:
          type: string
        kind:
          type: string
          enum: [joint, tool, link, adapter]
        inverted:
          type: boolean
        serial:
          type: [string, "null"]
        bus_id:
          type: [integer, "null"]
        parent:
          type: [integer, "null"]
        port:
          type: [string, "null"]
        connection_angle:
          description: Degrees; one of the interface's allowed angles.
          type: [integer, "null"]
        joint:
          oneOf:
            - type: "null"
            - type: object
              additionalProperties: false
              required: [name, angle, lower, upper, axis]
              properties:
                name:
                  type: string
                angle:
                  type: number
                lower:
                  type: number
                upper:
                  type: number
                axis:
                  $ref: "#/components/schemas/Vec3"
        links:
          type: array
          items:
            type: object
            additionalProperties: false
            required: [name, link, pose]
            properties:
              name:
                description: The URDF link name.
                type: string
              link:
                description: The link's name in the module type.
                type: string
              pose:
                $ref: "#/components/schemas/Pose"
        tool_frame:
          $ref: "#/components/schemas/Pose"
        install:
          description: Identify only. `upright` or `inverted`.
          type: string
          enum: [upright, inverted]
        connection_cost:
          description: Identify only. Eq. 3 cost of the connection to the parent.
          type: [number, "null"]
        joint_angle:
          description: Identify only. The estimated joint angle.
          oneOf:
            - type: "null"
            - type: object
              additionalProperties: false
              required: [value, sigma, determined, source]
              properties:
                value:
                  description: Radians; null when the image does not determine it.
                  type: [number, "null"]
                sigma:
                  description: Standard deviation, radians.
                  type: [number, "null"]
                determined:
                  description: |
                    Whether an MES may act on the value: the image fixes it (no second valley
                    or reading that fits as well) with σ at most 2°/3, so it is known to 2° at
                    three standard deviations, and it lies within the joint's limits (to three
                    σ). An angle past them, at which no robot stands, is never determined: the
                    answer is then `partial`, with a warning naming the joint.
                  type: boolean
                source:
                  description: What the first estimate came from.
                  type: string
                  enum: [two_bundles, neighbour, none]
        camera_pose:
          description: Identify only. The module's attach frame in the camera frame.
          $ref: "#/components/schemas/Pose"
    Corners:
      description: Pixels; bottom-left, bottom-right, top-right, top-left of the upright tag.
      type: array
      minItems: 4
      maxItems: 4
      items:
        type: array
        minItems: 2
        maxItems: 2
        items:
          type: number
    DetectionOptions:
      type: object
      additionalProperties: false
      properties:
        camera:
          type: string
        fx:
          type: number
        fy:
          type: number
        cx:
          type: number
        cy:
          type: number
        k1:
          type: number
        k2:
          type: number
        p1:
          type: number
        p2:
          type: number
        k3:
          type: number
        family:
          type: string
        decimate:
          type: number
        sigma:
          type: number
        refine_edges:
          type: boolean
        sharpening:
          type: number
        max_hamming:
          type: integer
    IdentifyOptions:
      type: object
      additionalProperties: false
      properties:
        async:
          description: "Answer 202 at once (as `Prefer: respond-async`)."
          type: boolean
        camera:
          type: string
        fx:
          type: number
        fy:
          type: number
        cx:
          type: number
        cy:
          type: number
        k1:
          type: number
        k2:
          type: number
        p1:
          type: number
        p2:
          type: number
        k3:
          type: number
        family:
          type: string
        decimate:
          type: number
        sigma:
          type: number
        refine_edges:
          type: boolean
        sharpening:
          type: number
        max_hamming:
          type: integer
        base:
          type: string
        urdf:
          type: boolean
        xacro:
          type: boolean
        max_edge_cost:
          type: number
        ambiguity_margin:
          type: number
        expect:
          type: string
        expect_modules:
          type: integer
          minimum: 1
    IdentificationSummary:
      type: object
      required: [id, state, status, chain, serials, photo_sha256, async, created_at, finished_at]
      properties:
        id:
          type: string
        state:
          type: string
          enum: [queued, running, done, failed]
        status:
          description: The answer's status once done.
          type: [string, "null"]
          enum: [complete, partial, ambiguous, null]
        chain:
          type: [string, "null"]
        serials:
          type: array
          items:
            type: string
        photo_sha256:
          type: string
        async:
          type: boolean
        created_at:
          type: string
        finished_at:
          type: [string, "null"]
    IdentificationPage:
      type: object
      additionalProperties: false
      required: [items, next_cursor]
      properties:
        items:
          type: array
          items:
            allOf:
              - $ref: "#/components/schemas/IdentificationSummary"
              - type: object
                required: [url]
                properties:
                  url:
                    type: string
        next_cursor:
          type: [string, "null"]
    IdentificationRecord:
      allOf:
        - $ref: "#/components/schemas/IdentificationSummary"
        - type: object
          required: [photo, options, result, problem, timings_ms, service_version, idempotency_key, started_at, links]
          properties:
            photo:
              type: object
              additionalProperties: false
              required: [sha256, bytes, count, format, kept_until]
              properties:
                sha256:
                  description: Of the one photo; of several, the SHA-256 of their SHA-256s in hex, one per line, in order.
                  type: string
                bytes:
                  description: All photos together.
                  type: integer
                count:
                  description: How many photos the identification took.
                  type: integer
                format:
                  description: Of the first photo.
                  type: string
                kept_until:
                  description: When the stored photos are deleted; null once they are, or when photos are not kept.
                  type: [string, "null"]
            options:
              description: The options the request set (without the answer mode).
              type: object
            result:
              oneOf:
                - type: "null"
                - $ref: "#/components/schemas/IdentifyAnswer"
            problem:
              oneOf:
                - type: "null"
                - $ref: "#/components/schemas/Problem"
            timings_ms:
              description: Stage times, plus `queue` (waiting for a worker), `worker` and `total`.
              type: object
              additionalProperties:
                type: number
            service_version:
              type: string
            idempotency_key:
              type: [string, "null"]
            started_at:
              type: [string, "null"]
            links:
              type: object
              additionalProperties: false
              required: [self, urdf, xacro, overlay]
              properties:
                self:
                  type: string
                urdf:
                  type: string
                xacro:
                  type: string
                overlay:
                  type: string
    IdentifyAnswer:
      type: object
      additionalProperties: false
      required: [id, status, chain, serials, base, cost, modules, base_pose, reference_photo, joint_states, alternative, alternatives, unattached, gaps, open_ends, expectation, rejected, residuals, image, camera, tags, photos, next_photo, warnings, timings_ms, urdf, xacro]
      properties:
        id:
          description: The identification's ID (`/v1/identifications/{id}`).
          type: string
        status:
          type: string
          enum: [complete, partial, ambiguous]
        chain:
          description: The chain in the paper's notation, base first (null when nothing was placed).
          type: [string, "null"]
        serials:
          description: Serials of the chain's modules, in the chain's order.
          type: array
          items:
            type: string
        base:
          oneOf:
            - type: "null"
            - type: object
              additionalProperties: false
              required: [serial, rule]
              properties:
                serial:
                  type: string
                rule:
                  type: string
                  enum: [requested, default]
        cost:
          description: Sum of the connections' Eq. 3 costs.
          type: [number, "null"]
        modules:
          type: array
          items:
            $ref: "#/components/schemas/ModuleDescription"
        base_pose:
          description: The robot's base frame in the camera frame of the reference photo.
          oneOf:
            - type: "null"
            - $ref: "#/components/schemas/Pose"
        reference_photo:
          description: |
            Index into `photos` of the photo whose camera frame `base_pose` and the modules'
            `camera_pose` are in: the one that shows the most module links (the first of
            equals); null when no photo gave a link pose.
          type: [integer, "null"]
        joint_states:
          type: object
          additionalProperties:
            type: number
        alternative:
          description: With `ambiguous`, the second tree.
          oneOf:
            - type: "null"
            - type: object
              additionalProperties: false
              required: [chain, serials, cost, best_cost, differs_in]
              properties:
                chain:
                  type: string
                serials:
                  type: array
                  items:
                    type: string
                cost:
                  type: number
                best_cost:
                  type: number
                differs_in:
                  description: Serials of the modules whose mount or install direction the two readings disagree on (their joints, and their parents', are not `determined`).
                  type: array
                  items:
                    type: string
        alternatives:
          description: |
            Every reading within `ambiguity_margin` of the best, best first (`alternative` is
            the first): other chains among the runner-up forests, or a lone module's other
            install direction. A joint is `determined` only where every one of them agrees.
          type: array
          items:
            type: object
            additionalProperties: false
            required: [chain, serials, cost, best_cost, differs_in]
            properties:
              chain:
                type: string
              serials:
                type: array
                items:
                  type: string
              cost:
                type: number
              best_cost:
                type: number
              differs_in:
                type: array
                items:
                  type: string
        unattached:
          description: Detected modules not in the chain, and why.
          type: array
          items:
            type: object
            additionalProperties: false
            required: [serial, type, reason]
            properties:
              serial:
                type: string
              type:
                type: string
              reason:
                type: string
        gaps:
          description: Places where a module the image does not show probably sits.
          type: array
          items:
            type: object
            additionalProperties: false
            required: [between, distance, reason]
            properties:
              between:
                type: array
                items:
                  type: string
                minItems: 2
                maxItems: 2
              distance:
                type: number
              reason:
                type: string
        open_ends:
          description: |
            Free ports of the tree (a chain end that is not a tool, a hub's empty port), and the
            flange the base stands on when the request did not name the base: a module the photo
            does not show could sit there. Without a met `expect`, any makes the answer
            `partial`.
          type: array
          items:
            type: object
            additionalProperties: false
            required: [serial, type, port, reason]
            properties:
              serial:
                type: string
              type:
                type: string
              port:
                type: string
              reason:
                type: string
        expectation:
          description: "`expect` or `expect_modules` held against the tree; null when neither was given."
          oneOf:
            - type: "null"
            - type: object
              additionalProperties: false
              required: [modules, placed, missing, extra, met]
              properties:
                modules:
                  description: Modules expected.
                  type: integer
                placed:
                  description: Modules placed in the tree.
                  type: integer
                missing:
                  description: Expected serials not placed.
                  type: array
                  items:
                    type: string
                extra:
                  description: Placed serials not expected.
                  type: array
                  items:
                    type: string
                met:
                  type: boolean
        rejected:
          type: array
          items:
            $ref: "#/components/schemas/RejectedTag"
        residuals:
          description: Reprojection residuals after the chain-wide refinement.
          oneOf:
            - type: "null"
            - type: object
              additionalProperties: false
              required: [rms_px, tags]
              properties:
                rms_px:
                  type: number
                tags:
                  type: array
                  items:
                    type: object
                    additionalProperties: false
                    required: [id, serial, photo, rms_px]
                    properties:
                      id:
                        type: integer
                      serial:
                        type: string
                      photo:
                        description: The photo the tag was seen in (index into `photos`).
                        type: integer
                      rms_px:
                        type: number
        image:
          description: The first photo's image (every photo's is in `photos`).
          $ref: "#/components/schemas/ImageInfo"
        camera:
          description: The first photo's camera.
          $ref: "#/components/schemas/CameraUsed"
        tags:
          description: The first photo's tags.
          type: array
          items:
            $ref: "#/components/schemas/LocatedTag"
        photos:
          description: Every photo of the identification, in the order given, and how it took part.
          type: array
          items:
            $ref: "#/components/schemas/PhotoAnswer"
        next_photo:
          description: |
            Where to take the next photo from: one suggestion per item the photos leave open
            (an open end, unless `expect` is met, an undetermined joint, a module of an ambiguous reading, an
            unattached module (one only a photo left out showed from the way round the photos
            have covered least), a gap, a fit too poor to be complete: `poor_fit`, the module whose
            tags fit worst; a module `expect` names that no placed photo shows: `missing`, whose
            `say` names the photo left out that showed it, if one did; looked for at the free
            ports it must stand on, or, with none, from the way round the robot the photos have
            covered least, at the last photo's height), with the module and side it needs, a direction computed
            from the model (the port's outward axis, or the least-seen tag slot's normal on
            the needed side), and that direction as a walk from the last photo. Empty when
            the answer is `complete`. Views the robot's own bodies hide are chosen only when no other is left;
            suggestions whose view serves the most items (others within 30°) come first, and those
            from a direction a photo was already taken from (within 15°) after all the others.
          type: array
          items:
            type: object
            additionalProperties: false
            required: [item, serial, side, direction, azimuth_deg, elevation_deg, walk_deg, raise_deg, from_photo, distance_ratio, say]
            properties:
              item:
                type: string
                enum: [open_end, undetermined_joint, ambiguous, unattached, gap, poor_fit, missing]
              serial:
                type: string
              side:
                description: The side of the module the photo must show.
                type: string
              direction:
                description: From the robot toward where the camera should stand, a unit vector in the base frame (z up from the base flange).
                type: array
                items:
                  type: number
                minItems: 3
                maxItems: 3
              azimuth_deg:
                description: The direction's azimuth about the base's z axis, degrees (the `azimuth` of `chainsight render --camera`, in degrees).
                type: number
              elevation_deg:
                description: Its elevation above the base's x-y plane, held between −15° and 70°.
                type: number
              walk_deg:
                description: From the camera of the photo `from_photo` names, how far to walk around the robot, degrees, positive to your right as you face it; about the vertical that two level photos at least 30° apart show (the cross product of their cameras' x axes), else about the base's z, turned over when it points down the last photo.
                type: [number, "null"]
              raise_deg:
                description: How much higher to look from than the photo `from_photo` names, degrees.
                type: [number, "null"]
              from_photo:
                description: The photo (index as given, from 0) the walk is measured from, the last one placed among the others. When a later photo shows too little of the robot to place, the person is sent back to this one (`say` says so), and the next suggestion goes first (the first one's view, where that photo was likely taken, failed).
                type: [integer, "null"]
              distance_ratio:
                description: With `expect`, where the photo `from_photo` names shows the robot small in its frame, the distance from the robot to take this one from, as a share of that photo's (as near as the whole robot still fills at most 80 % of the frame's narrower field of view, and only when that is more than a fifth nearer; the whole robot is what the photos read, grown by the extent of each expected module not yet in the tree, its type's or, where the inventory cannot tell its type, the catalog's largest module's); null to keep the distance.
                type: [number, "null"]
              say:
                description: The same in words, for a person with a phone.
                type: string
        warnings:
          type: array
          items:
            type: string
        timings_ms:
          type: object
          additionalProperties:
            type: number
        urdf:
          type: [string, "null"]
        xacro:
          type: [string, "null"]
    Scan:
      type: object
      additionalProperties: false
      required: [id, state, photo_count, max_photos, options, result, identification_id, created_at, updated_at, closed_at, links]
      properties:
        id:
          type: string
        state:
          description: |
            `open` takes photos. `closed`: closed by `/close` (`identification_id` names the
            record made), or left without a new photo for `CHAINSIGHT_SCAN_IDLE_S` seconds
            (its last answer stays, its photos are deleted, `identification_id` is null).
          type: string
          enum: [open, closed]
        photo_count:
          type: integer
        max_photos:
          type: integer
        options:
          description: The scan's options as given.
          type: object
        result:
          description: The answer for all photos so far (its `id` is the scan's); null before the first photo.
          oneOf:
            - type: "null"
            - $ref: "#/components/schemas/IdentifyAnswer"
        identification_id:
          description: The identification made when the scan was closed.
          type: [string, "null"]
        created_at:
          type: string
        updated_at:
          type: string
        closed_at:
          type: [string, "null"]
        links:
          type: object
          additionalProperties: false
          required: [self, photos, close, identification]
          properties:
            self:
              type: string
            photos:
              type: string
            close:
              type: string
            identification:
              type: [string, "null"]
    PhotoAnswer:
      type: object
      additionalProperties: false
      required: [photo, registration, shared_links, agreeing_links, reason, camera_in_base, rms_px, image, camera, tags, rejected, detection_passes, timings_ms]
      properties:
        photo:
          description: Its index, in the order the photos were given.
          type: integer
        registration:
          description: |
            How the photo took part. `reference`: every pose is in its camera frame.
            `registered`: its camera was placed through two or more links it shares with the
            photos placed before it, and they agree. `one_link`: placed through a single shared
            link, which nothing checks. `one_ambiguous_link`: it shares a single link, whose lone
            tag fits its mirror pose too, so either pose would place the camera; left out.
            `settled_by_chain`: as `one_ambiguous_link`, but placed each way only one way (or
            ways that agree on every connection and joint) let the chain fit every photo within
            the fit limit (all corners together, and this photo's own corners unless the others fit as
            poorly), with the photos placed before keeping their fit, and place more
            modules than without it: placed that way.
            `moved`: two or more shared links do not fit where the
            other photos put them (or fewer than two fit): the robot moved between photos, or
            the photo is misread; it is left out. `unconnected`: it shares no link with the
            others; left out. `unused`: no camera for it, or no link pose in it.
          type: string
          enum: [reference, registered, one_link, one_ambiguous_link, settled_by_chain, moved, unconnected, unused]
        shared_links:
          description: Links it shares with the photos placed before it.
          type: integer
        agreeing_links:
          description: Of those, the ones that fit where the other photos put them.
          type: integer
        reason:
          type: [string, "null"]
        camera_in_base:
          description: Where its camera stood in the robot's base frame, when it was used and a robot found.
          oneOf:
            - type: "null"
            - $ref: "#/components/schemas/Pose"
        rms_px:
          description: RMS of the robot's tag corners in this photo after the refinement over all photos.
          type: [number, "null"]
        image:
          $ref: "#/components/schemas/ImageInfo"
        camera:
          $ref: "#/components/schemas/CameraUsed"
        tags:
          type: array
          items:
            $ref: "#/components/schemas/LocatedTag"
        rejected:
          type: array
          items:
            $ref: "#/components/schemas/RejectedTag"
        detection_passes:
          $ref: "#/components/schemas/DetectionPasses"
        timings_ms:
          type: object
          additionalProperties:
            type: number
    CameraFields:
      description: |
        Pinhole intrinsics in pixels of a `width` × `height` image. Refused (422 on profiles,
        400 as identify options) unless `fx` and `fy` are 0.05 to 100 times the larger side
        (fields of view from about 0.6° to 170°), `cx` lies in [0, width], `cy` in [0, height],
        and every distortion coefficient is at most 100 in size.
      type: object
      required: [width, height, fx, fy, cx, cy]
      properties:
        width:
          type: integer
          minimum: 1
        height:
          type: integer
          minimum: 1
        fx:
          type: number
        fy:
          type: number
        cx:
          type: number
        cy:
          type: number
        distortion:
          description: k1, k2, p1, p2, k3.
          type: array
          minItems: 5
          maxItems: 5
          items:
            type: number
    CameraProfile:
      allOf:
        - $ref: "#/components/schemas/CameraFields"
      type: object
      required: [name]
      properties:
        name:
          type: string
          pattern: "^[A-Za-z0-9][A-Za-z0-9._-]{0,63}$"
      unevaluatedProperties: false
    CameraRecord:
      allOf:
        - $ref: "#/components/schemas/CameraFields"
      type: object
      required: [name, version, created_at, updated_at, distortion]
      properties:
        name:
          type: string
        version:
          type: integer
        created_at:
          type: string
        updated_at:
          type: string
      unevaluatedProperties: false
    ImageInfo:
      type: object
      additionalProperties: false
      required: [format, width, height, orientation]
      properties:
        format:
          type: string
          enum: [jpeg, png]
        width:
          type: integer
        height:
          type: integer
        orientation:
          description: The EXIF orientation applied (1 = as stored).
          type: integer
    CameraUsed:
      description: The camera of the upright image, and where it came from.
      oneOf:
        - type: "null"
        - type: object
          additionalProperties: false
          required: [source, estimate, width, height, fx, fy, cx, cy, distortion]
          properties:
            source:
              type: string
              enum: [request, profile, exif]
            estimate:
              type: boolean
            width:
              type: integer
            height:
              type: integer
            fx:
              type: number
            fy:
              type: number
            cx:
              type: number
            cy:
              type: number
            distortion:
              type: array
              items:
                type: number
    LocatedTag:
      type: object
      additionalProperties: false
      required: [family, id, hamming, decision_margin, corners, center, serial, type, link, slot, module_status, bus_id]
      properties:
        family:
          type: string
        id:
          type: integer
        hamming:
          type: integer
        decision_margin:
          type: number
        corners:
          $ref: "#/components/schemas/Corners"
        center:
          type: array
          items:
            type: number
        serial:
          type: string
        type:
          type: string
        link:
          type: string
        slot:
          type: string
        module_status:
          $ref: "#/components/schemas/Status"
        bus_id:
          type: [integer, "null"]
    RejectedTag:
      type: object
      additionalProperties: false
      required: [family, id, corners, reason]
      properties:
        family:
          type: string
        id:
          type: integer
        corners:
          $ref: "#/components/schemas/Corners"
        reason:
          type: string
    DetectionPasses:
      description: |
        How the detector read the photo. Without `decimate`, the decimation is chosen from the
        tags found: a pass at decimate 2 over the whole image, skipping parts whose grey levels
        differ by less than 20 (`contrast`); then, when the tags found say that a smaller tag of
        the robot could have been missed, a pass at 1.5 or 1 over the part of the image where
        the robot can be, and when they say that a fainter one could have been (the faintest
        found under 4 × 20 grey levels from border to quiet zone), a pass there at the library's
        contrast, 5; when even decimate 1 would miss its smallest tags and the robot's part is a
        quarter of the image or less, a pass over that part enlarged twice (`decimate` 0.5); and every tag not yet read at full
        resolution is read again at decimate 1 in a window around it, skipping the parts of
        the window that differ by less than half that tag's own contrast (the README's
        "Automatic decimation"). A first pass that finds nothing is followed by whole-image passes at 1.5
        and then 1 until one finds a tag. When the tags found read their bits faintly (blur),
        a pass over a copy of the robot's part of the image with the blur measured on the least
        clear tag undone (`deblurred`), or, over a part larger than 4 MP, sharpened
        (`sharpened`). A photo of several on which no tag decodes, when the others measured a
        blur, is read again by the same rule on a copy of the whole image deconvolved by the
        lower median of their blurs: those passes follow the first, each with that
        `deblurred`. When no photo measured a blur, each photo on which no tag decodes is in
        turn deconvolved by 2.2, 2.9, 3.9, 5.3 and 7.1 px and read at decimate 2 (one pass
        each, with the σ tried as `deblurred`) until a tag decodes; the blur measured on that
        tag then reads every such photo as above. A photo larger than 4 MP whose sharpest
        edges are blurred over several pixels is read by this rule on a copy reduced by 2, 3
        or 4 (`reduced`; sharpened where bits read faintly, never deconvolved), and its tags
        then read again at full resolution in a window each (a last pass without `reduced`).
        With `decimate`, one pass at that decimation over the whole image.
      type: array
      items:
        type: object
        additionalProperties: false
        required: [decimate, contrast, regions, tags]
        properties:
          decimate:
            description: The detector's decimation for the pass; 0.5 for a copy enlarged twice.
            type: number
          contrast:
            description: |
              Grey levels (of 255) a tag's border and quiet zone had to differ by for this pass
              to find it: the detector skips parts of the image whose levels differ by less
              within a few pixels. 5 (the C library's own) with `decimate`. For the windows
              around tags read again, the lowest of their floors (each window at half its tag's
              own contrast, or at the floor the robot's part was read at where that is higher
              or where the tag's own floor loses it).
            type: integer
            minimum: 0
            maximum: 255
          regions:
            description: The parts of the image read, each `[x0, y0, x1, y1]` pixels (x1, y1 exclusive).
            type: array
            items:
              type: array
              items:
                type: integer
                minimum: 0
              minItems: 4
              maxItems: 4
          tags:
            description: Tags the pass found (for the window pass, tags read again).
            type: integer
            minimum: 0
          sharpened:
            description: |
              Present on a pass over a sharpened copy of the robot's part of the image (the
              tags found read their bits faintly, the mark of blur): the unsharp mask's width
              in pixels.
            type: number
            exclusiveMinimum: 0
          deblurred:
            description: |
              Present on a pass over a copy deconvolved by the blur measured on the least clear
              tag found (a Gaussian of this standard deviation, pixels; a Wiener filter), or,
              for a photo on which nothing decoded, by the blur the other photos measured, or
              the σ tried in the search for a blur when no photo measured one.
            type: number
            exclusiveMinimum: 0
          reduced:
            description: |
              Present on a pass over a copy of the photo reduced by this factor (each pixel the
              mean of a square of them), because its sharpest edges showed no detail finer
              (the README's "Automatic decimation", step 0). The pass's `decimate`, `regions`
              and `sharpened` are in the photo's terms (the copy's decimation times this).
            type: integer
            minimum: 2
            maximum: 4
    DetectionAnswer:
      type: object
      additionalProperties: false
      required: [image, camera, poses_unavailable, tags, rejected, links, warnings, detection_passes, timings_ms]
      properties:
        image:
          $ref: "#/components/schemas/ImageInfo"
        camera:
          $ref: "#/components/schemas/CameraUsed"
        poses_unavailable:
          type: [string, "null"]
        tags:
          type: array
          items:
            $ref: "#/components/schemas/LocatedTag"
        rejected:
          type: array
          items:
            $ref: "#/components/schemas/RejectedTag"
        links:
          type: array
          items:
            type: object
            additionalProperties: false
            required: [serial, type, link, pose, rms_px, tags, ambiguous, alternative_rms_px]
            properties:
              serial:
                type: string
              type:
                type: string
              link:
                type: string
              pose:
                $ref: "#/components/schemas/Pose"
              rms_px:
                description: Reprojection RMS of the link's tag corners, pixels.
                type: number
              tags:
                type: array
                items:
                  type: integer
              ambiguous:
                description: Another, clearly different pose explains the corners nearly as well.
                type: boolean
              alternative_rms_px:
                type: [number, "null"]
        warnings:
          type: array
          items:
            type: string
        detection_passes:
          $ref: "#/components/schemas/DetectionPasses"
        timings_ms:
          type: object
          additionalProperties:
            type: number
